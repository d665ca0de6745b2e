<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="passthrough_contact"
  instantiationToken="{5b1e0c4a-7d1f-4e8a-9c33-passthrough3}"
  description="Schedule pass-through contact estimator (test FMU): s_hat = s_phi, delayed by lag_samples communication points"
  generationTool="footfall tests (hand-written)"
  variableNamingConvention="flat">
  <CoSimulation
    modelIdentifier="passthrough_contact_fmi3"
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
    <Boolean name="s_phi" valueReference="1" causality="input" variability="discrete" start="true true true true" description="Scheduled contact per leg FR, FL, RR, RL">
      <Dimension start="4"/>
    </Boolean>
    <Boolean name="s_hat" valueReference="2" causality="output" variability="discrete" description="Contact estimate per leg: s_phi lag_samples points earlier">
      <Dimension start="4"/>
    </Boolean>
    <Int32 name="lag_samples" valueReference="3" causality="parameter" variability="fixed" start="0" min="0" description="Delay of the estimate in communication points"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="1"/>
  </ModelStructure>
</fmiModelDescription>
