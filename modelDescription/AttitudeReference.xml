<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AttitudeReference" guid="{1f8fa99a-520e-58c3-9226-a60ba5f70fa5}" description="Desired quadrotor attitude (ZYX Euler angles) and its first three time derivatives, analytic" version="0.1.0" generationTool="fmi2-export (Rust)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="attitude_reference" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
      <DisplayUnit name="deg/s3" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Profile" description="Which reference trajectory is produced">
      <Enumeration>
        <Item name="paper" value="1" description="Section 5 of the paper: theta 30 deg sin(2 pi t/10); psi 0, 5 deg from 16 s, 10 deg sin(2 pi t/8) from 32 s"/>
        <Item name="custom" value="2" description="Per axis: offset + step_height for t &gt;= step_time + amplitude sin(2 pi frequency t + phase)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings (always reported, whatever the debug logging setting)"/>
    <Category name="logStatusDiscard" description="Steps that could not be completed (always reported)"/>
    <Category name="logStatusError" description="Errors, with the reason (always reported)"/>
    <Category name="logStatusFatal" description="Fatal errors (always reported)"/>
    <Category name="logEvents" description="Initialization, steps that end early, resets"/>
    <Category name="logAll" description="Everything above and below"/>
    <Category name="logCalls" description="A trace of every FMI call (on with loggingOn or with every category, or by name)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="50.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="phi_ref" valueReference="0" description="desired phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="1" description="desired theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref" valueReference="2" description="desired psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_d1" valueReference="3" description="first derivative of the desired phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_d1" valueReference="4" description="first derivative of the desired theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_d1" valueReference="5" description="first derivative of the desired psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_d2" valueReference="6" description="second derivative of the desired phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_d2" valueReference="7" description="second derivative of the desired theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_d2" valueReference="8" description="second derivative of the desired psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_d3" valueReference="9" description="third derivative of the desired phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_d3" valueReference="10" description="third derivative of the desired theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_d3" valueReference="11" description="third derivative of the desired psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="profile" valueReference="12" description="Reference trajectory" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Profile" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phi.offset" valueReference="13" description="custom profile: constant offset of phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi.step_time" valueReference="14" description="custom profile: time of the step of phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi.step_height" valueReference="15" description="custom profile: height of the step of phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi.amplitude" valueReference="16" description="custom profile: sine amplitude of phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi.frequency" valueReference="17" description="custom profile: sine frequency of phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi.phase" valueReference="18" description="custom profile: sine phase of phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta.offset" valueReference="19" description="custom profile: constant offset of theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta.step_time" valueReference="20" description="custom profile: time of the step of theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta.step_height" valueReference="21" description="custom profile: height of the step of theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta.amplitude" valueReference="22" description="custom profile: sine amplitude of theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta.frequency" valueReference="23" description="custom profile: sine frequency of theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta.phase" valueReference="24" description="custom profile: sine phase of theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi.offset" valueReference="25" description="custom profile: constant offset of psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi.step_time" valueReference="26" description="custom profile: time of the step of psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi.step_height" valueReference="27" description="custom profile: height of the step of psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi.amplitude" valueReference="28" description="custom profile: sine amplitude of psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi.frequency" valueReference="29" description="custom profile: sine frequency of psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi.phase" valueReference="30" description="custom profile: sine phase of psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="2" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="3" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="4" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="5" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="6" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="7" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="8" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="9" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="10" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="11" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="12" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
