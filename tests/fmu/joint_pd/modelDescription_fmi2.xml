<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="joint_pd_controller"
  guid="{8c2f4d1e-3a6b-4f0c-b1d7-jointpd2}"
  description="Joint PD controller (test FMU): tau = kp (q_nom - q) - kd qd per joint, holding a nominal stance"
  generationTool="footfall tests (hand-written)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="joint_pd_fmi2"
    canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"/>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi2Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real/></ScalarVariable>
    <ScalarVariable name="q_joint[0]" valueReference="1" causality="input" variability="continuous" description="Measured joint angle FR abad [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[1]" valueReference="2" causality="input" variability="continuous" description="Measured joint angle FR hip [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[2]" valueReference="3" causality="input" variability="continuous" description="Measured joint angle FR knee [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[3]" valueReference="4" causality="input" variability="continuous" description="Measured joint angle FL abad [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[4]" valueReference="5" causality="input" variability="continuous" description="Measured joint angle FL hip [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[5]" valueReference="6" causality="input" variability="continuous" description="Measured joint angle FL knee [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[6]" valueReference="7" causality="input" variability="continuous" description="Measured joint angle RR abad [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[7]" valueReference="8" causality="input" variability="continuous" description="Measured joint angle RR hip [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[8]" valueReference="9" causality="input" variability="continuous" description="Measured joint angle RR knee [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[9]" valueReference="10" causality="input" variability="continuous" description="Measured joint angle RL abad [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[10]" valueReference="11" causality="input" variability="continuous" description="Measured joint angle RL hip [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_joint[11]" valueReference="12" causality="input" variability="continuous" description="Measured joint angle RL knee [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[0]" valueReference="13" causality="input" variability="continuous" description="Measured joint rate FR abad [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[1]" valueReference="14" causality="input" variability="continuous" description="Measured joint rate FR hip [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[2]" valueReference="15" causality="input" variability="continuous" description="Measured joint rate FR knee [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[3]" valueReference="16" causality="input" variability="continuous" description="Measured joint rate FL abad [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[4]" valueReference="17" causality="input" variability="continuous" description="Measured joint rate FL hip [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[5]" valueReference="18" causality="input" variability="continuous" description="Measured joint rate FL knee [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[6]" valueReference="19" causality="input" variability="continuous" description="Measured joint rate RR abad [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[7]" valueReference="20" causality="input" variability="continuous" description="Measured joint rate RR hip [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[8]" valueReference="21" causality="input" variability="continuous" description="Measured joint rate RR knee [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[9]" valueReference="22" causality="input" variability="continuous" description="Measured joint rate RL abad [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[10]" valueReference="23" causality="input" variability="continuous" description="Measured joint rate RL hip [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="qd_joint[11]" valueReference="24" causality="input" variability="continuous" description="Measured joint rate RL knee [rad/s]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="tau_joint[0]" valueReference="25" causality="output" variability="continuous" initial="calculated" description="Joint torque FR abad over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[1]" valueReference="26" causality="output" variability="continuous" initial="calculated" description="Joint torque FR hip over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[2]" valueReference="27" causality="output" variability="continuous" initial="calculated" description="Joint torque FR knee over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[3]" valueReference="28" causality="output" variability="continuous" initial="calculated" description="Joint torque FL abad over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[4]" valueReference="29" causality="output" variability="continuous" initial="calculated" description="Joint torque FL hip over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[5]" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Joint torque FL knee over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[6]" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Joint torque RR abad over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[7]" valueReference="32" causality="output" variability="continuous" initial="calculated" description="Joint torque RR hip over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[8]" valueReference="33" causality="output" variability="continuous" initial="calculated" description="Joint torque RR knee over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[9]" valueReference="34" causality="output" variability="continuous" initial="calculated" description="Joint torque RL abad over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[10]" valueReference="35" causality="output" variability="continuous" initial="calculated" description="Joint torque RL hip over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="tau_joint[11]" valueReference="36" causality="output" variability="continuous" initial="calculated" description="Joint torque RL knee over the next step [N m]"><Real/></ScalarVariable>
    <ScalarVariable name="kp" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="Joint stiffness [N m/rad]"><Real start="300"/></ScalarVariable>
    <ScalarVariable name="kd" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="Joint damping [N m s/rad]"><Real start="8"/></ScalarVariable>
    <ScalarVariable name="q_nom_abad" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Nominal abad angle, every leg [rad]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="q_nom_hip" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Nominal hip angle, every leg [rad]"><Real start="-0.8"/></ScalarVariable>
    <ScalarVariable name="q_nom_knee" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Nominal knee angle, every leg [rad]"><Real start="1.6"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies="2 14" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="3 15" dependenciesKind="dependent dependent"/>
      <Unknown index="28" dependencies="4 16" dependenciesKind="dependent dependent"/>
      <Unknown index="29" dependencies="5 17" dependenciesKind="dependent dependent"/>
      <Unknown index="30" dependencies="6 18" dependenciesKind="dependent dependent"/>
      <Unknown index="31" dependencies="7 19" dependenciesKind="dependent dependent"/>
      <Unknown index="32" dependencies="8 20" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="9 21" dependenciesKind="dependent dependent"/>
      <Unknown index="34" dependencies="10 22" dependenciesKind="dependent dependent"/>
      <Unknown index="35" dependencies="11 23" dependenciesKind="dependent dependent"/>
      <Unknown index="36" dependencies="12 24" dependenciesKind="dependent dependent"/>
      <Unknown index="37" dependencies="13 25" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="26" dependencies="2 14"/>
      <Unknown index="27" dependencies="3 15"/>
      <Unknown index="28" dependencies="4 16"/>
      <Unknown index="29" dependencies="5 17"/>
      <Unknown index="30" dependencies="6 18"/>
      <Unknown index="31" dependencies="7 19"/>
      <Unknown index="32" dependencies="8 20"/>
      <Unknown index="33" dependencies="9 21"/>
      <Unknown index="34" dependencies="10 22"/>
      <Unknown index="35" dependencies="11 23"/>
      <Unknown index="36" dependencies="12 24"/>
      <Unknown index="37" dependencies="13 25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
