#!/usr/bin/env python3
"""Writes the seed corpora of the FMU call-sequence fuzzers:
tests/fuzz/corpus/fmi{2,3}_calls/seed_* (the estimator FMU) and
tests/fuzz/corpus/plant_fmi{2,3}_calls/seed_* (the plant FMU).

The byte programs follow the readers in tests/fmu/fmi_fuzz_program.hpp and the opcode tables
(`enum Op`) of tests/fuzz/fmi2_calls_fuzz.cpp / fmi3_calls_fuzz.cpp; change them together.
Crash inputs kept as regression cases (crash-*) are not touched; regression_* are programs
for fixed bugs that the fuzzers' harness checks could not see as a crash.

    python3 tests/fmu/make_fmi_fuzz_seeds.py
"""
import os
import struct

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Opcodes (same numbers in both harnesses; 2 is SetupExperiment in FMI 2 and the other
# instantiate functions in FMI 3, 22 status queries / the types without variables).
INSTANTIATE, FREE, SETUP_OR_OTHER, ENTER_INIT, EXIT_INIT, TERMINATE, RESET = range(7)
SET_REAL, GET_REAL, SET_INT, GET_INT, SET_BOOL, GET_BOOL, SET_STRING, GET_STRING = range(7, 15)
DO_STEP, GET_STATE, SET_STATE, FREE_STATE, SERIALIZE, DESERIALIZE = range(15, 21)
DEBUG_LOGGING, STATUS_OR_TYPES, UNSUPPORTED, RUN, VERSION = range(21, 26)

# real() palette bytes
R_ZERO, R_ONE = 0x60, 0x70
R_NAN, R_INF = 0xA0, 0xB1  # quiet NaN, +inf
R_HUGE = 0xC0              # 1e308


# step() / time() palette bytes (the first byte >= 160 resp. >= 176 with that remainder)
def step_code(case):  # 1 NaN, 2 +inf, 3 -inf, 4 -h, 5 0, 6 1e300, 8 denormal, 10 h (1 + 1e-8)
    return 168 + case


def time_code(case):  # 0 raw, 1 NaN, 2 inf, 3 now + h, 4 now - h, 5 0, 6 -1, 7 1e300
    return 176 + case


# Float64 inputs (elements) and all settable Float64 values (inputs + parameters), both
# versions, in the variable table's order (inputs first); from the built FMU's
# modelDescription.xml (causality input / parameter of the Real variables), and the Boolean
# input elements a tick sets. Change them with the tables (fmu/include/footfall/fmu/
# variables.hpp, plant_variables.hpp).
MODELS = {
    "estimator": dict(n_in=56, n_set=103, n_bool_in=4),
    "plant": dict(n_in=12, n_set=48, n_bool_in=0),
}
# The plant's settable Float64 values (FMI 2 scalars / FMI 3 elements) by index.
PLANT_TAU = range(0, 12)
PLANT_SAMPLE_PERIOD = 12
PLANT_STAND = range(13, 25)
PLANT_STIFFNESS, PLANT_DISSIPATION = 28, 29
PLANT_RTOL, PLANT_ATOL_Q, PLANT_ATOL_U = 43, 44, 45
PLANT_DEFAULTS = ([0.0] * 12 + [1e-3] + [0, -0.8, 1.6] * 4 +
                  [0.001, 0.0, 9.81, 1e5, 2.0, 0.8, 0.02, 0.02, 1.0, 0.0,
                   0.5, 1e-3, 1e-2, 5e-3, 5e-3, 2e-2, 5e-2, 2e-2, 1e-3, 1e-5, 1e-2, 0.0, 0.3])


def r_small(k):
    """real(): a plausible value k / 32 (k in -128 .. 127)."""
    return [0x00, k & 0xFF]


def r_raw(x):
    """real(): the raw double x."""
    return [0x80] + list(struct.pack("<d", x))


class P:
    def __init__(self, version, model="estimator"):
        self.v = version
        self.m = model
        self.n_in = MODELS[model]["n_in"]
        self.n_set = MODELS[model]["n_set"]
        self.n_bool_in = MODELS[model]["n_bool_in"]
        self.b = bytearray()

    def raw(self, *xs):
        for x in xs:
            if isinstance(x, (list, tuple, bytes, bytearray)):
                self.b += bytes(x)
            else:
                self.b.append(x & 0xFF)
        return self

    # --- calls
    def instantiate(self, slot=0, logging=False, guid=0, res=0, functions=0, name=0):
        if self.v == 2:
            # slot, name, guid, fmuType, resource location, location NULL?, functions, logging
            return self.raw(INSTANTIATE, slot, name, guid, 0, res, 0, functions, int(logging))
        # slot, name, token, resource path, path NULL?, logging, event/early, required, logger
        return self.raw(INSTANTIATE, slot, name, guid, res, 0, int(logging), 0, 0, functions)

    def setup_and_enter(self, h=0, start=None):
        start_bytes = [0] if start is None else [0xC0, 0x80] + start  # real(): raw double
        args = [h, 0, R_ZERO] + start_bytes + [0, R_ZERO]
        if self.v == 2:
            self.raw(SETUP_OR_OTHER, *args)
            return self.raw(ENTER_INIT, h)
        return self.raw(ENTER_INIT, *args)

    def exit_init(self, h=0):
        return self.raw(EXIT_INIT, h)

    def run(self, h=0, ticks=7, wiggle=0):
        assert ticks < 8  # run_ticks reads the count as u8 % 8 (and at most 8 in all run)
        self.raw(RUN, h, ticks)
        if self.v == 3:
            self.raw(0)  # nValues of the output read: exact
        for k in range(ticks):
            vals = [((k * 7 + i * 3) * wiggle) % 16 - 8 for i in range(self.n_in)]
            self.raw([x & 0xFF for x in vals])
            self.raw([(k // 4 + leg) % 2 for leg in range(self.n_bool_in)])  # s_phi
        return self

    def do_step(self, h=0, t=0, step=0, nulls=0):
        self.raw(DO_STEP, h, t, step)
        if self.v == 3:
            self.raw(nulls)
        return self.raw(0)

    def set_real(self, h, values, mode=0, count=None, nulls=0):
        """mode < 64: all inputs + parameters of the type; else a random list of picks."""
        self.raw(SET_REAL, h, mode)
        if count is not None:
            self.raw(count)
        if self.v == 3:
            self.raw(0)  # nValues exact
        self.raw(values)
        return self.raw(nulls)

    def get(self, op, h=0, mode=0, nulls=0):
        self.raw(op, h, mode)
        if self.v == 3:
            self.raw(0)
        return self.raw(nulls)

    def get_state(self, slot=0, ref=0, new=True):
        return self.raw(GET_STATE, slot, ref, 0 if new else 200)

    def set_state(self, h=0, slot=0, ref=0):
        return self.raw(SET_STATE, h, slot, ref)

    def free_state(self, slot=0, ref=0):
        return self.raw(FREE_STATE, slot, 0, ref, 0)

    def serialize(self, h=0, slot=0, ref=0):
        return self.raw(SERIALIZE, h, slot, ref, 0, 0)

    def deserialize(self, slot=0, ref=0, edits=()):
        """edits: (kind, at, payload): kind < 128 set a byte (payload [value]), < 192 write a
        hostile double (payload [real() code]), < 224 truncate at `at` (no payload), else
        append (payload [n, byte * n])."""
        self.raw(DESERIALIZE, slot, 0, len(edits))
        for kind, at, payload in edits:
            self.raw(kind, at & 0xFF, at >> 8, payload)
        return self.raw(ref, 0, 0)

    def set_by_vr(self, h, op, values):
        """Sets the scalars {vr: value code(s)} in one call (a list of raw u32 picks)."""
        assert len(values) <= 12  # count(): a byte < 224 is n % 13
        self.raw(op, h, 200, len(values))
        for vr in values:
            self.raw(0xE0, list(struct.pack("<I", vr)))
        if self.v == 3:
            self.raw(0)  # nValues exact
        for code in values.values():
            self.raw(code)
        return self.raw(0)

    def set_string(self, h, palette_index):
        self.raw(SET_STRING, h, 0)  # the String inputs / parameters: urdf
        if self.v == 3:
            self.raw(0)
        return self.raw(palette_index, 0)

    def simple(self, op, h=0):
        return self.raw(op, h)

    def free(self, slot=0):
        return self.raw(FREE, slot)


def valid_run(v, m="estimator"):
    p = P(v, m).instantiate().setup_and_enter().exit_init()
    # (8 accepted doSteps in all: the harness's kMaxSteps)
    p.run(ticks=3, wiggle=1).run(ticks=2, wiggle=2)
    p.get(GET_REAL).get(GET_INT).get(GET_BOOL).get(GET_STRING)
    p.get_state().serialize().run(ticks=1, wiggle=3)
    p.deserialize(ref=1).set_state(ref=1).run(ticks=1, wiggle=1)
    p.do_step().free_state().free_state(ref=1)
    return p.simple(TERMINATE).simple(RESET).free()


def misuse(v, m="estimator"):
    p = P(v, m)
    p.do_step()                   # no instance
    p.instantiate()
    p.do_step().get(GET_REAL)      # before initialization
    p.exit_init()                  # not in initialization mode
    p.setup_and_enter().setup_and_enter()  # twice
    # NaN / inf / huge inputs (all refused or accepted as a whole)
    p.set_real(0, [R_NAN] * p.n_in + [R_ZERO] * (p.n_set - p.n_in))
    p.set_real(0, [R_INF] * p.n_in + [R_ZERO] * (p.n_set - p.n_in))
    p.exit_init()
    for case in (1, 2, 3, 4, 5, 6, 8, 10):  # NaN, inf, -inf, -h, 0, 1e300, denormal, h(1+1e-8)
        p.do_step(step=step_code(case))
    for case in (1, 2, 3, 4, 7):  # NaN, inf, now + h, now - h, 1e300
        p.do_step(t=time_code(case))
    p.do_step()
    # unknown value references: a list of 8 raw u32 picks
    p.raw(GET_REAL, 0, 200, 8)
    for vr in (0xFFFFFFFF, 99, 1000, 0x7FFFFFFF, 0, 600, 5, 101):
        p.raw(0xE0, vr & 0xFF, (vr >> 8) & 0xFF, (vr >> 16) & 0xFF, vr >> 24)
    if v == 3:
        p.raw(0)
    p.raw(0)
    p.set_real(0, [R_ONE] * p.n_set)  # parameters after initialization: refused
    p.simple(TERMINATE).do_step().simple(TERMINATE)
    p.free().free().do_step().simple(RESET)  # double free, calls on a freed instance
    p.raw(FREE, 240)               # a foreign handle
    return p


def hostile_parameters(v, m="estimator"):
    p = P(v, m).instantiate()
    # every input and parameter huge, then NaN, then plausible
    p.set_real(0, [R_HUGE] * p.n_set)
    p.set_real(0, [0xD7] * p.n_set)  # -1.0
    p.set_string(0, 4)             # urdf = "../cheetah3.urdf"
    p.setup_and_enter(start=[0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xEF, 0x7F])  # start = DBL_MAX
    p.exit_init()
    p.simple(RESET)
    p.set_string(0, 1)             # urdf = ""
    p.setup_and_enter().exit_init()
    p.simple(RESET)
    p.set_string(0, 7)             # urdf = "./cheetah3.urdf"
    p.set_real(0, r_small(1) * p.n_set)
    p.setup_and_enter().exit_init().run(ticks=7, wiggle=5)
    return p.free()


def two_instances(v, m="estimator"):
    p = P(v, m).instantiate(0).instantiate(1, logging=True)
    for h in (0, 1):
        p.setup_and_enter(h).exit_init(h)
    p.run(0, ticks=2, wiggle=1).run(1, ticks=2, wiggle=2)
    p.get_state(0, 0).get_state(1, 0)
    p.set_state(1, 0, 0)           # instance 1 gets a state of instance 0: refused
    p.serialize(0, 0, 0)
    p.deserialize(1, 2)            # instance 0's bytes into instance 1
    p.set_state(1, 1, 2).run(1, ticks=2)
    p.free(0)
    p.set_state(1, 0, 0)           # a state of a freed instance
    p.run(1, ticks=2)
    return p.free(1)


def corrupted_states(v, m="estimator"):
    p = P(v, m).instantiate().setup_and_enter().exit_init().run(ticks=5, wiggle=1)
    p.get_state().serialize()
    # flip bytes in the header, the mode, the values and the estimator state; truncate; extend
    p.deserialize(ref=1, edits=[(0, 0, [0x47])])            # magic
    p.deserialize(ref=2, edits=[(0, 24, [0x03])])           # mode
    p.deserialize(ref=2, edits=[(0x80, 60, [R_NAN])])       # a value NaN
    p.deserialize(ref=3, edits=[(0xC0, 200, [])])           # truncated
    p.deserialize(ref=3, edits=[(0xE0, 0, [16] + [0x41] * 16)])  # trailing bytes
    for ref in (1, 2, 3):
        p.set_state(0, 0, ref)
    p.run(ticks=3)
    return p.free()


def nonfinite_state(v, m="estimator"):
    """A serialized state with NaN written over the parameter sample_period (byte 885: 45 +
    8 * its Float64 slot 105; slave_impl.hpp save()) or over the start time (byte 28),
    deserialized and set: both refused since the FMU checks restored values like a setter's
    (before, a NaN start time made doStep accept any communication point)."""
    p = P(v, m).instantiate().setup_and_enter().exit_init().run(ticks=2, wiggle=1)
    p.get_state().serialize()
    p.deserialize(ref=1, edits=[(0x80, 885, [R_NAN])])
    p.deserialize(ref=2, edits=[(0x80, 28, [R_NAN])])  # the start time
    p.set_state(0, 0, 1).set_state(0, 0, 2)
    p.do_step(step=step_code(6)).do_step(step=step_code(1)).do_step()
    return p.free()


def debug_logging(v, m="estimator"):
    p = P(v, m).instantiate(logging=True)
    p.raw(DEBUG_LOGGING, 0, 1, 3, 0, 1, 6, 0)  # on: logEvents, logCalls, "bogus"
    p.raw(DEBUG_LOGGING, 0, 1, 2, 0, 1, 0)     # on: logEvents, logCalls
    p.setup_and_enter().exit_init().run(ticks=7, wiggle=3)
    p.do_step(step=0xA1)
    p.raw(DEBUG_LOGGING, 0, 0, 0, 0)           # all debug categories off
    if v == 2:
        p.raw(STATUS_OR_TYPES, 0, 1, 0, 1)  # fmi2GetRealStatus(fmi2PendingStatus)
        p.raw(UNSUPPORTED, 0, 2, [0] * 8, 0)  # fmi2GetDirectionalDerivative
    else:
        p.raw(STATUS_OR_TYPES, 0, 1, 0, 3, 0, 2)  # fmi3GetInt8 of one Float64 vr
        p.raw(UNSUPPORTED, 0, 2, [0] * 8, 0, 5)  # fmi3UpdateDiscreteStates
    p.raw(VERSION)
    return p.free()


# ---- the plant (value references of plant_variables.hpp)
VR_SAMPLE_PERIOD, VR_URDF, VR_SEED = 600, 601, 602
VR_STIFFNESS, VR_DISSIPATION, VR_RTOL, VR_ATOL_Q, VR_ATOL_U = 640, 641, 680, 681, 682
VR_ROTORS, VR_ACTUATOR, VR_ENCODER, VR_RHS, VR_RESTART = 651, 652, 660, 683, 684
VR_VELOCITY_CUTOFF = 661
VR_MAX_STEPS, VR_MAX_STEP, VR_ANALYTIC, VR_LSETUP, VR_DGAMMA, VR_JAC = 685, 686, 688, 689, 690, 691
VR_KEEP_HISTORY = 692
# integer() codes of the Int32 parameters' defaults after seed, robot.rotors, sensors.encoder_counts and
# integrator.rhs: integrator.max_steps 20000 (a raw u32), .lsetup_max_steps 20, .jac_max_steps 51.
I_DEFAULT_LIMITS = [7] + list(struct.pack("<I", 20000)) + [0, 20, 0, 51]


def plant_long_run(v, m="plant"):
    """Defaults, then 420 valid doSteps with small finite torques (|tau| <= 2 N.m: the robot
    sags onto the ground), the outputs read now and then."""
    p = P(v, m).instantiate().setup_and_enter().exit_init()
    for k in range(60):
        p.run(ticks=7, wiggle=k % 5 + 1)
        if k % 10 == 9:
            p.get(GET_REAL).get(GET_BOOL)
    p.do_step(step=step_code(10)).do_step(t=time_code(4))  # refused: off the grid
    p.get(GET_REAL).get(GET_STRING)
    return p.simple(TERMINATE).free()


def plant_save_restore(v, m="plant"):
    """A state saved after 35 samples, restored (also through its serialized bytes) after
    more steps and after a reset, and the run continued from it."""
    p = P(v, m).instantiate().setup_and_enter().exit_init()
    for k in range(5):
        p.run(ticks=7, wiggle=k + 1)
    p.get_state(ref=0).serialize(ref=0)
    p.run(ticks=7, wiggle=2).run(ticks=7, wiggle=3)
    p.set_state(ref=0).get(GET_REAL)
    p.deserialize(ref=1).set_state(ref=1).run(ticks=7, wiggle=4)
    p.get_state(ref=2).set_state(ref=0).set_state(ref=2).run(ticks=3)
    p.simple(RESET).set_state(ref=1).run(ticks=5, wiggle=1).get(GET_REAL)
    p.free_state(ref=0).free_state(ref=1).set_state(ref=1)  # a freed state
    return p.free()


def plant_bad_parameters(v, m="plant"):
    """Parameters NaN, out of range and at the ends of their ranges (stiffness 1e9, tolerances
    1e-12: CVODE's worst case, initialized but not stepped: outside the harness's box,
    fmi_fuzz_model.hpp), bad integers and URDF names, h = 1 s (charged 1000 units: skipped),
    torques 1e308."""
    p = P(v, m).instantiate()
    p.set_by_vr(0, SET_REAL, {VR_STIFFNESS: R_NAN, VR_RTOL: R_INF})  # refused by the setter
    p.set_by_vr(0, SET_REAL, {VR_SAMPLE_PERIOD: 0xD7, VR_DISSIPATION: R_HUGE})  # -1, 1e308
    p.setup_and_enter().exit_init()  # refused: out of range
    p.simple(RESET)
    p.raw(SET_INT, 0, 0)  # seed, rotors, encoder_counts, integrator_rhs, the three step limits
    if v == 3:
        p.raw(0)
    p.raw(0, 0xFF, 4, 3, 0, 5, 3, 3, 3, 0)  # -1, 1, 0, 5, 0, 0, 0
    p.setup_and_enter().exit_init()  # refused
    p.simple(RESET)
    for urdf in (6, 5, 1):  # "missing.urdf", "/etc/passwd", ""
        p.set_string(0, urdf).setup_and_enter().exit_init().simple(RESET)
    p.set_by_vr(0, SET_REAL, {VR_STIFFNESS: r_raw(1e9), VR_RTOL: r_raw(1e-12),
                              VR_ATOL_Q: r_raw(1e-12), VR_ATOL_U: r_raw(1e-12)})
    p.setup_and_enter().exit_init()
    p.do_step().do_step().do_step().do_step()  # skipped by the harness
    p.simple(RESET)
    p.set_by_vr(0, SET_REAL, {VR_SAMPLE_PERIOD: R_ONE})  # h = 1 s
    p.raw(SET_BOOL, 0, 200, 1, 0xE0, list(struct.pack("<I", VR_ACTUATOR)))
    if v == 3:
        p.raw(0)
    p.raw(0, 0)  # actuator off
    p.setup_and_enter().exit_init().run(ticks=2)
    p.simple(RESET)
    p.set_real(0, [R_HUGE] * 12 + [R_ZERO] * (p.n_set - 12))  # torques 1e308, zero parameters
    p.setup_and_enter().exit_init().do_step()
    return p.free()


def plant_integrator_options(v, m="plant"):
    """The other integrator and model options: CVODE restarted at every sample, the Eigen
    right-hand side, lumped rotors, the joint-rate low-pass, h = 2 ms; 35 doSteps and a
    save / restore."""
    p = P(v, m).instantiate()
    p.raw(SET_INT, 0, 0)  # seed, rotors, encoder_counts, integrator_rhs, the step limits
    if v == 3:
        p.raw(0)
    p.raw(0, 3, 0, 1, 0, 64, 4, I_DEFAULT_LIMITS, 0)  # 3, 1 (lumped), 64, 1, the defaults
    p.raw(SET_BOOL, 0, 200, 1, 0xE0, list(struct.pack("<I", VR_RESTART)))
    if v == 3:
        p.raw(0)
    p.raw(1, 0)  # restart_at_samples on
    p.set_by_vr(0, SET_REAL, {VR_SAMPLE_PERIOD: r_raw(2e-3), VR_VELOCITY_CUTOFF: r_raw(50.0)})
    p.setup_and_enter().exit_init()
    for k in range(3):
        p.run(ticks=7, wiggle=k + 1)
    p.get_state(ref=0).run(ticks=7, wiggle=4).set_state(ref=0).run(ticks=7, wiggle=5)
    p.get(GET_REAL).get(GET_INT).get(GET_BOOL)
    return p.free()


def plant_integrator_limits(v, m="plant"):
    """CVODE's step and Jacobian settings: a new difference-quotient Jacobian and LU at every
    step, max_step 2e-4 (5 steps a sample), dgamma_lsetup 0.01, no state history (getFMUState
    refused); then, after a reset, the in-range extremes (stiffness 1e9, tolerances 1e-12)
    that the harness runs only because integrator_max_steps = 10 caps each doStep."""
    p = P(v, m).instantiate()
    p.set_by_vr(0, SET_INT, {VR_MAX_STEPS: [0, 50], VR_LSETUP: 4, VR_JAC: 4})  # 50, 1, 1
    p.set_by_vr(0, SET_BOOL, {VR_ANALYTIC: 0, VR_KEEP_HISTORY: 0})
    p.set_by_vr(0, SET_REAL, {VR_MAX_STEP: r_raw(2e-4), VR_DGAMMA: r_raw(0.01)})
    p.setup_and_enter().exit_init()
    p.run(ticks=2, wiggle=1)
    p.get_state(ref=0).set_state(ref=0)  # refused: no history
    p.get(GET_REAL).get(GET_INT).get(GET_BOOL)
    p.simple(RESET)
    p.set_by_vr(0, SET_REAL, {VR_STIFFNESS: r_raw(1e9), VR_RTOL: r_raw(1e-12),
                              VR_ATOL_Q: r_raw(1e-12), VR_ATOL_U: r_raw(1e-12)})
    p.set_by_vr(0, SET_INT, {VR_MAX_STEPS: [0, 10]})
    p.setup_and_enter().exit_init()
    p.do_step().do_step().get(GET_REAL)  # capped: CV_TOO_MUCH_WORK after 10 steps
    p.simple(RESET).setup_and_enter().exit_init().get_state(ref=1)  # history kept again
    p.do_step().set_state(ref=1)
    return p.free()


PLANT_SEEDS = {
    "seed_integrator_limits": plant_integrator_limits,
    "seed_integrator_options": plant_integrator_options,
    "seed_long_run": plant_long_run,
    "seed_save_restore": plant_save_restore,
    "seed_bad_parameters": plant_bad_parameters,
    "seed_valid_run": valid_run,
    "seed_misuse": misuse,
    "seed_hostile_parameters": hostile_parameters,
    "seed_two_instances": two_instances,
    "seed_corrupted_states": corrupted_states,
    "seed_debug_logging": debug_logging,
}

SEEDS = {
    "seed_valid_run": valid_run,
    "seed_misuse": misuse,
    "seed_hostile_parameters": hostile_parameters,
    "seed_two_instances": two_instances,
    "seed_corrupted_states": corrupted_states,
    "seed_debug_logging": debug_logging,
    "regression_nonfinite_state": nonfinite_state,
}


def main():
    for model, prefix, seeds in (("estimator", "", SEEDS), ("plant", "plant_", PLANT_SEEDS)):
        for v in (2, 3):
            d = os.path.join(ROOT, "tests", "fuzz", "corpus", f"{prefix}fmi{v}_calls")
            os.makedirs(d, exist_ok=True)
            for name, make in seeds.items():
                with open(os.path.join(d, name), "wb") as f:
                    f.write(bytes(make(v, model).b))
            print(f"{d}: {len(seeds)} seeds")


if __name__ == "__main__":
    main()
