import json,glob
for f in sorted(glob.glob('b_*.json')):
    j=json.load(open(f)); b=j['benchmarks'][0]
    print("%-32s st/s %.3f rhs/s %.2f trunk %.2e rpy %.2e foot %.2e floor %s/%s fell %d rt %.1f" % (f[2:-5], b['steps_per_sample'], b['rhs_per_sample'], b['max_trunk_pos_err_m'], b['max_trunk_rpy_err_rad'], b['max_foot_z_err_m'], '%.1e'%b['floor_trunk_pos_m'] if 'floor_trunk_pos_m' in b else '-', '%.1e'%b['floor_foot_z_m'] if 'floor_foot_z_m' in b else '-', b['fell'], b['real_time_factor']))
