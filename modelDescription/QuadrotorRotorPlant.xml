<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorRotorPlant" guid="{1940f34c-82ad-5ca3-9cc6-6985dc38b230}" description="Quadrotor attitude dynamics at rotor level: X mixing with saturation priorities, four lagged and delayed rotors, rigid body as a unit quaternion; the QuadrotorAttitudePlant contract" version="0.1.0" generationTool="fmi2-export (Rust)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="quadrotor_rotor_plant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="RotorResponse" description="What follows a rotor&apos;s command with the first-order lag">
      <Enumeration>
        <Item name="speed" value="1" description="the rotor speed; thrust k_F w^2 (the real motor)"/>
        <Item name="thrust" value="2" description="the thrust itself (the idealized actuator; with T_up = T_down = T_a and no saturation it is the FOPTD plant)"/>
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
    <ScalarVariable name="u_x" valueReference="0" description="commanded torque about body x, held over the step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_y" valueReference="1" description="commanded torque about body y, held over the step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_z" valueReference="2" description="commanded torque about body z, held over the step" causality="input" variability="continuous">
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
    <ScalarVariable name="thrust_offset" valueReference="6" description="collective thrust command above the hover thrust mass * g" causality="input" variability="continuous">
      <Real unit="N" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="7" description="Euler angle phi (ZYX), measured: with noise.angle_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="8" description="Euler angle theta (ZYX) in [-90, 90] deg, measured: with noise.angle_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="9" description="Euler angle psi (ZYX), measured: with noise.angle_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x" valueReference="10" description="body rate about x, measured: with noise.rate_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y" valueReference="11" description="body rate about y, measured: with noise.rate_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_z" valueReference="12" description="body rate about z, measured: with noise.rate_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x" valueReference="13" description="torque the rotors deliver about x (thrust moments and drag), measured: with noise.torque_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y" valueReference="14" description="torque the rotors deliver about y (thrust moments and drag), measured: with noise.torque_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z" valueReference="15" description="torque the rotors deliver about z (thrust moments and drag), measured: with noise.torque_std" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f1_x" valueReference="16" description="true kinematic disturbance f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f1_y" valueReference="17" description="true kinematic disturbance f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f1_z" valueReference="18" description="true kinematic disturbance f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="f2_x" valueReference="19" description="true lumped torque f2 = J omega_dot - tau: -omega x (J omega + h e_z) - h_dot e_z + d_tau" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f2_y" valueReference="20" description="true lumped torque f2 = J omega_dot - tau: -omega x (J omega + h e_z) - h_dot e_z + d_tau" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f2_z" valueReference="21" description="true lumped torque f2 = J omega_dot - tau: -omega x (J omega + h e_z) - h_dot e_z + d_tau" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f3_x" valueReference="22" description="true actuator disturbance f3 = T_a tau_dot + tau - u" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f3_y" valueReference="23" description="true actuator disturbance f3 = T_a tau_dot + tau - u" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f3_z" valueReference="24" description="true actuator disturbance f3 = T_a tau_dot + tau - u" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d1_x" valueReference="25" description="time derivative of f1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d1_y" valueReference="26" description="time derivative of f1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d1_z" valueReference="27" description="time derivative of f1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d2_x" valueReference="28" description="second time derivative of f1 (right derivative of the rotor states)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d2_y" valueReference="29" description="second time derivative of f1 (right derivative of the rotor states)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f1_d2_z" valueReference="30" description="second time derivative of f1 (right derivative of the rotor states)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f2_d1_x" valueReference="31" description="time derivative of f2, d_tau held" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="f2_d1_y" valueReference="32" description="time derivative of f2, d_tau held" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="f2_d1_z" valueReference="33" description="time derivative of f2, d_tau held" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_true" valueReference="34" description="Euler angle phi without sensor noise: what tracking is judged on" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_true" valueReference="35" description="Euler angle theta without sensor noise: what tracking is judged on" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi_true" valueReference="36" description="Euler angle psi without sensor noise: what tracking is judged on" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_1" valueReference="37" description="speed of rotor 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_2" valueReference="38" description="speed of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_3" valueReference="39" description="speed of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_4" valueReference="40" description="speed of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.thrust_1" valueReference="41" description="thrust of rotor 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.thrust_2" valueReference="42" description="thrust of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.thrust_3" valueReference="43" description="thrust of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.thrust_4" valueReference="44" description="thrust of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="saturated.roll_pitch" valueReference="45" description="1 when, during the last step, the allocation had the roll and pitch torque scaled down; else 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="saturated.thrust" valueReference="46" description="1 when, during the last step, the allocation had the collective thrust moved to make room for roll and pitch; else 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="saturated.yaw" valueReference="47" description="1 when, during the last step, the allocation had the yaw torque scaled down; else 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J_x" valueReference="48" description="moment of inertia about body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.1025"/>
    </ScalarVariable>
    <ScalarVariable name="J_y" valueReference="49" description="moment of inertia about body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.0859"/>
    </ScalarVariable>
    <ScalarVariable name="J_z" valueReference="50" description="moment of inertia about body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.115"/>
    </ScalarVariable>
    <ScalarVariable name="T_a" valueReference="51" description="time constant of the controller&apos;s FOPTD actuator model; only defines f3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="t_d" valueReference="52" description="transport delay of the rotor commands" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="phi_0" valueReference="53" description="initial phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_0" valueReference="54" description="initial theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_0" valueReference="55" description="initial psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x_0" valueReference="56" description="initial body rate about x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y_0" valueReference="57" description="initial body rate about y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_z_0" valueReference="58" description="initial body rate about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x_0" valueReference="59" description="torque the rotors start settled on about x; also the command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y_0" valueReference="60" description="torque the rotors start settled on about y; also the command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z_0" valueReference="61" description="torque the rotors start settled on about z; also the command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="62" description="largest RK4 sub-step inside a communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000001" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="63" description="mass; the collective thrust is mass * g + thrust_offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.01" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="64" description="arm length, centre to rotor axis (X configuration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.k_F" valueReference="65" description="rotor thrust coefficient: thrust = k_F w^2 (w in rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="0.000000000001" max="1.0" start="0.00004"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.k_M" valueReference="66" description="rotor drag coefficient: drag torque = k_M w^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.000000000000001" max="1.0" start="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.T_up" valueReference="67" description="rotor time constant when speeding up" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.T_down" valueReference="68" description="rotor time constant when slowing down" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_min" valueReference="69" description="lowest rotor speed (idle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="100000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_max" valueReference="70" description="highest rotor speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="100000.0" start="670.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.J_r" valueReference="71" description="spin inertia of one rotor (gyroscopic and reaction torques; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_capacity" valueReference="72" description="commands the delay line holds within the last t_d (one per communication point); 40001 = t_d / 1 us + 1" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="40001"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.response" valueReference="73" description="what the rotor lag acts on" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RotorResponse" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="noise.angle_std" valueReference="74" description="standard deviation of the Gaussian noise on phi, theta, psi (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise.rate_std" valueReference="75" description="standard deviation of the Gaussian noise on omega_x, omega_y, omega_z (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise.torque_std" valueReference="76" description="standard deviation of the Gaussian noise on tau_x, tau_y, tau_z (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise.seed" valueReference="77" description="seed of the sensor noise" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gust.rms_x" valueReference="78" description="RMS of the gust torque about body x, added to d_tau_x (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.rms_y" valueReference="79" description="RMS of the gust torque about body y, added to d_tau_y (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.rms_z" valueReference="80" description="RMS of the gust torque about body z, added to d_tau_z (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.f_min" valueReference="81" description="lower edge of the gust&apos;s band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gust.f_max" valueReference="82" description="upper edge of the gust&apos;s band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust.components" valueReference="83" description="sinusoids per axis in the gust" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="16"/>
    </ScalarVariable>
    <ScalarVariable name="gust.seed" valueReference="84" description="seed of the gust&apos;s frequencies and phases" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="9" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="10" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="11" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="12" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="13" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="14" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="15" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="16" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="17" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="18" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="19" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="23" dependencies="1 2 3 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="24" dependencies="1 2 3 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="25" dependencies="1 2 3 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="35" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="36" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="37" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="38" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="39" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="40" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="41" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="42" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="43" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="44" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="45" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="46" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="47" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="48" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
