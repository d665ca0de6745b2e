<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="passthrough_contact"
  guid="{5b1e0c4a-7d1f-4e8a-9c33-passthrough2}"
  description="Schedule pass-through contact estimator (test FMU): s_hat = s_phi, delayed by lag_samples communication points"
  generationTool="footfall tests (hand-written)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="passthrough_contact_fmi2"
    canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"/>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi2Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real/></ScalarVariable>
    <ScalarVariable name="s_phi[0]" valueReference="1" causality="input" variability="discrete" description="Scheduled contact FR"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="s_phi[1]" valueReference="2" causality="input" variability="discrete" description="Scheduled contact FL"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="s_phi[2]" valueReference="3" causality="input" variability="discrete" description="Scheduled contact RR"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="s_phi[3]" valueReference="4" causality="input" variability="discrete" description="Scheduled contact RL"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="s_hat[0]" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Contact estimate FR"><Boolean/></ScalarVariable>
    <ScalarVariable name="s_hat[1]" valueReference="6" causality="output" variability="discrete" initial="calculated" description="Contact estimate FL"><Boolean/></ScalarVariable>
    <ScalarVariable name="s_hat[2]" valueReference="7" causality="output" variability="discrete" initial="calculated" description="Contact estimate RR"><Boolean/></ScalarVariable>
    <ScalarVariable name="s_hat[3]" valueReference="8" causality="output" variability="discrete" initial="calculated" description="Contact estimate RL"><Boolean/></ScalarVariable>
    <ScalarVariable name="lag_samples" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Delay of the estimate in communication points"><Integer start="0" min="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="9" dependencies="5" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="2"/>
      <Unknown index="7" dependencies="3"/>
      <Unknown index="8" dependencies="4"/>
      <Unknown index="9" dependencies="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
