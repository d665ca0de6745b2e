<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="joint_pd_controller"
  instantiationToken="{8c2f4d1e-3a6b-4f0c-b1d7-jointpd3}"
  description="Joint PD controller (test FMU): tau = kp (q_nom - q) - kd qd per joint, holding a nominal stance"
  generationTool="footfall tests (hand-written)"
  variableNamingConvention="flat">
  <CoSimulation
    modelIdentifier="joint_pd_fmi3"
    canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUState="false"
    canSerializeFMUState="false"
    providesIntermediateUpdate="false"
    hasEventMode="false"/>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi3Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="q_joint" valueReference="1" causality="input" variability="continuous" start="0" description="Measured joint angles, leg-major FR, FL, RR, RL x abad, hip, knee [rad]">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="qd_joint" valueReference="2" causality="input" variability="continuous" start="0" description="Measured joint rates [rad/s]">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="tau_joint" valueReference="3" causality="output" variability="continuous" description="Joint torques over the next step [N m]">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="kp" valueReference="4" causality="parameter" variability="fixed" start="300" description="Joint stiffness [N m/rad]"/>
    <Float64 name="kd" valueReference="5" causality="parameter" variability="fixed" start="8" description="Joint damping [N m s/rad]"/>
    <Float64 name="q_nom_abad" valueReference="6" causality="parameter" variability="fixed" start="0" description="Nominal abad angle, every leg [rad]"/>
    <Float64 name="q_nom_hip" valueReference="7" causality="parameter" variability="fixed" start="-0.8" description="Nominal hip angle, every leg [rad]"/>
    <Float64 name="q_nom_knee" valueReference="8" causality="parameter" variability="fixed" start="1.6" description="Nominal knee angle, every leg [rad]"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="1 2"/>
  </ModelStructure>
</fmiModelDescription>
