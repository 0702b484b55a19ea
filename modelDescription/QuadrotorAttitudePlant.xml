<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorAttitudePlant" guid="{a4dff8f7-758c-5487-8481-8010fcb6f712}" description="Quadrotor attitude dynamics: ZYX Euler kinematics, rigid body with gyroscopic coupling, first-order-plus-time-delay actuator per axis" version="0.1.0" generationTool="fmi2-export (Rust)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="quadrotor_attitude_plant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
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
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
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
    <ScalarVariable name="u_x" valueReference="0" description="commanded torque about body x" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_y" valueReference="1" description="commanded torque about body y" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_z" valueReference="2" description="commanded torque about body z" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_tau_x" valueReference="3" description="external disturbance torque about body x" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_tau_y" valueReference="4" description="external disturbance torque about body y" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_tau_z" valueReference="5" description="external disturbance torque about body z" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="6" description="Euler angle phi (ZYX), measured: with noise.angle_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="7" description="Euler angle theta (ZYX), measured: with noise.angle_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="8" description="Euler angle psi (ZYX), measured: with noise.angle_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x" valueReference="9" description="body rate about x, measured: with noise.rate_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y" valueReference="10" description="body rate about y, measured: with noise.rate_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_z" valueReference="11" description="body rate about z, measured: with noise.rate_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x" valueReference="12" description="torque the actuator delivers about x, measured: with noise.torque_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y" valueReference="13" description="torque the actuator delivers about y, measured: with noise.torque_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z" valueReference="14" description="torque the actuator delivers about z, measured: with noise.torque_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f1_x" valueReference="15" description="true kinematic disturbance f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f1_y" valueReference="16" description="true kinematic disturbance f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f1_z" valueReference="17" description="true kinematic disturbance f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f2_x" valueReference="18" description="true lumped torque disturbance f2 = -omega x (J omega) + d_tau + gust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f2_y" valueReference="19" description="true lumped torque disturbance f2 = -omega x (J omega) + d_tau + gust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f2_z" valueReference="20" description="true lumped torque disturbance f2 = -omega x (J omega) + d_tau + gust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f3_x" valueReference="21" description="true actuator disturbance f3 = u(t - t_d) - u(t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f3_y" valueReference="22" description="true actuator disturbance f3 = u(t - t_d) - u(t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f3_z" valueReference="23" description="true actuator disturbance f3 = u(t - t_d) - u(t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d1_x" valueReference="24" description="time derivative of f1 along the vector field" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d1_y" valueReference="25" description="time derivative of f1 along the vector field" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d1_z" valueReference="26" description="time derivative of f1 along the vector field" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d2_x" valueReference="27" description="second time derivative of f1 along the vector field (right derivative of tau)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d2_y" valueReference="28" description="second time derivative of f1 along the vector field (right derivative of tau)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d2_z" valueReference="29" description="second time derivative of f1 along the vector field (right derivative of tau)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f2_d1_x" valueReference="30" description="time derivative of f2 along the vector field" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="f2_d1_y" valueReference="31" description="time derivative of f2 along the vector field" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="f2_d1_z" valueReference="32" description="time derivative of f2 along the vector field" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="J_x" valueReference="33" description="moment of inertia about body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.1025"/>
    </ScalarVariable>
    <ScalarVariable name="J_y" valueReference="34" description="moment of inertia about body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.0859"/>
    </ScalarVariable>
    <ScalarVariable name="J_z" valueReference="35" description="moment of inertia about body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.115"/>
    </ScalarVariable>
    <ScalarVariable name="T_a" valueReference="36" description="actuator time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="t_d" valueReference="37" description="actuator transport delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="phi_0" valueReference="38" description="initial phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_0" valueReference="39" description="initial theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707863267948965" max="1.5707863267948965" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_0" valueReference="40" description="initial psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x_0" valueReference="41" description="initial body rate about x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y_0" valueReference="42" description="initial body rate about y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_z_0" valueReference="43" description="initial body rate about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x_0" valueReference="44" description="initial actuator torque about x; also the command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y_0" valueReference="45" description="initial actuator torque about y; also the command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z_0" valueReference="46" description="initial actuator torque about z; also the command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_capacity" valueReference="47" description="commands the delay line holds within the last t_d (one per communication point); 40001 = t_d / 1 us + 1" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="40001"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="48" description="largest RK4 sub-step inside a communication step; a step may take at most 1000000 sub-steps (h / max_step plus one per delay breakpoint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000001" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="noise.angle_std" valueReference="49" description="standard deviation of the Gaussian noise added to the measured phi, theta, psi at each communication point (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise.rate_std" valueReference="50" description="standard deviation of the Gaussian noise added to the measured omega_x, omega_y, omega_z at each communication point (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise.torque_std" valueReference="51" description="standard deviation of the Gaussian noise added to the measured tau_x, tau_y, tau_z at each communication point (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise.seed" valueReference="52" description="seed of the sensor noise: a sample depends only on it, the time and the channel" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gust.rms_x" valueReference="53" description="RMS of the gust torque added to d_tau_x inside the integrator (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.rms_y" valueReference="54" description="RMS of the gust torque added to d_tau_y inside the integrator (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.rms_z" valueReference="55" description="RMS of the gust torque added to d_tau_z inside the integrator (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.f_min" valueReference="56" description="lower edge of the gust&apos;s band (below gust.f_max)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gust.f_max" valueReference="57" description="upper edge of the gust&apos;s band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.components" valueReference="58" description="sinusoids per axis in the gust, one at a seeded frequency in each equal slice of the band" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="16"/>
    </ScalarVariable>
    <ScalarVariable name="gust.seed" valueReference="59" description="seed of the gust&apos;s frequencies and phases" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phi_true" valueReference="60" description="Euler angle phi without sensor noise (the state itself)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_true" valueReference="61" description="Euler angle theta without sensor noise (the state itself)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi_true" valueReference="62" description="Euler angle psi without sensor noise (the state itself)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="20" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="21" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="22" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="26" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="27" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="32" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="33" dependencies="4 5 6" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="8" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="9" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="10" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="11" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="12" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="13" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="14" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="15" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="16" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="17" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="18" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="19" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="20" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="21" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="22" dependencies="1 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="23" dependencies="2 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="24" dependencies="3 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="25" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="26" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="27" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="31" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="32" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="33" dependencies="4 5 6 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="61" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="62" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="63" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
