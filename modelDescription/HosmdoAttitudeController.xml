<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HosmdoAttitudeController" guid="{bf2da43c-f957-546a-bbb1-54eb79179c53}" description="Quadrotor attitude controller with high-order sliding-mode disturbance observers and actuator dynamics (FOPTD), sampled at the communication points" version="0.1.0" generationTool="fmi2-export (Rust)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="hosmdo_attitude_controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ControlMode" description="Which control law computes u">
      <Enumeration>
        <Item name="proposed" value="1" description="Eq. (30): designed with the actuator model, HOSMDO1-3"/>
        <Item name="reduced" value="2" description="Eq. (41): the same design with the actuator ignored, HOSMDO1-2"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TorqueSource" description="Where the applied torque x3 comes from">
      <Enumeration>
        <Item name="measured" value="1" description="the tau_x, tau_y, tau_z inputs"/>
        <Item name="virtual_sensor" value="2" description="the actuator model run on the controller&apos;s own commands (Remark 3)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Discretization" description="How the observers are discretized">
      <Enumeration>
        <Item name="implicit" value="1" description="backward Euler with the set-valued sign solved exactly, lag-corrected outputs"/>
        <Item name="taylor" value="2" description="explicit Euler plus Taylor terms (Livne and Levant)"/>
        <Item name="euler" value="3" description="explicit Euler, as in the paper"/>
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
    <ScalarVariable name="phi" valueReference="0" description="measured Euler angle phi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="1" description="measured Euler angle theta" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="2" description="measured Euler angle psi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x" valueReference="3" description="measured body rate about x" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y" valueReference="4" description="measured body rate about y" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_z" valueReference="5" description="measured body rate about z" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x" valueReference="6" description="measured actuator torque about x (ignored with the virtual sensor)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y" valueReference="7" description="measured actuator torque about y (ignored with the virtual sensor)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z" valueReference="8" description="measured actuator torque about z (ignored with the virtual sensor)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref" valueReference="9" description="desired phi, derivative 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="10" description="desired theta, derivative 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref" valueReference="11" description="desired psi, derivative 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_d1" valueReference="12" description="desired phi, derivative 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_d1" valueReference="13" description="desired theta, derivative 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_d1" valueReference="14" description="desired psi, derivative 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_d2" valueReference="15" description="desired phi, derivative 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_d2" valueReference="16" description="desired theta, derivative 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_d2" valueReference="17" description="desired psi, derivative 2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_d3" valueReference="18" description="desired phi, derivative 3" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_d3" valueReference="19" description="desired theta, derivative 3" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref_d3" valueReference="20" description="desired psi, derivative 3" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_x" valueReference="21" description="torque command about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u_y" valueReference="22" description="torque command about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u_z" valueReference="23" description="torque command about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roll.f1_hat" valueReference="24" description="roll: estimate of f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll.f1_d1_hat" valueReference="25" description="roll: estimate of f1&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll.f1_d2_hat" valueReference="26" description="roll: estimate of f1&apos;&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="roll.f2_hat" valueReference="27" description="roll: estimate of f2 = -omega x (J omega) + d_tau" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roll.f2_d1_hat" valueReference="28" description="roll: estimate of f2&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll.f3_hat" valueReference="29" description="roll: estimate of f3 = u(t - t_d) - u(t) (0 with the reduced law)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roll.e1" valueReference="30" description="roll: tracking error e1 = x1d - x1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="roll.e2" valueReference="31" description="roll: tracking error e2 = x2d - x2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll.e3" valueReference="32" description="roll: tracking error e3 = x3d - x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.f1_hat" valueReference="33" description="pitch: estimate of f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.f1_d1_hat" valueReference="34" description="pitch: estimate of f1&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.f1_d2_hat" valueReference="35" description="pitch: estimate of f1&apos;&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.f2_hat" valueReference="36" description="pitch: estimate of f2 = -omega x (J omega) + d_tau" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.f2_d1_hat" valueReference="37" description="pitch: estimate of f2&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.f3_hat" valueReference="38" description="pitch: estimate of f3 = u(t - t_d) - u(t) (0 with the reduced law)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.e1" valueReference="39" description="pitch: tracking error e1 = x1d - x1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.e2" valueReference="40" description="pitch: tracking error e2 = x2d - x2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.e3" valueReference="41" description="pitch: tracking error e3 = x3d - x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.f1_hat" valueReference="42" description="yaw: estimate of f1 = Theta_dot - omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.f1_d1_hat" valueReference="43" description="yaw: estimate of f1&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.f1_d2_hat" valueReference="44" description="yaw: estimate of f1&apos;&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.f2_hat" valueReference="45" description="yaw: estimate of f2 = -omega x (J omega) + d_tau" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.f2_d1_hat" valueReference="46" description="yaw: estimate of f2&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.f3_hat" valueReference="47" description="yaw: estimate of f3 = u(t - t_d) - u(t) (0 with the reduced law)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.e1" valueReference="48" description="yaw: tracking error e1 = x1d - x1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.e2" valueReference="49" description="yaw: tracking error e2 = x2d - x2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.e3" valueReference="50" description="yaw: tracking error e3 = x3d - x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="51" description="control law" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControlMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="torque_source" valueReference="52" description="source of x3" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TorqueSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="discretization" valueReference="53" description="observer discretization" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Discretization" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="J_x" valueReference="54" description="moment of inertia about x the controller is designed on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.1025"/>
    </ScalarVariable>
    <ScalarVariable name="J_y" valueReference="55" description="moment of inertia about y the controller is designed on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.0859"/>
    </ScalarVariable>
    <ScalarVariable name="J_z" valueReference="56" description="moment of inertia about z the controller is designed on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="1000.0" start="0.115"/>
    </ScalarVariable>
    <ScalarVariable name="T_a" valueReference="57" description="actuator time constant the controller is designed on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="t_d" valueReference="58" description="actuator transport delay (used by the virtual sensor)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="tau_x_0" valueReference="59" description="virtual sensor: initial torque and command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_y_0" valueReference="60" description="virtual sensor: initial torque and command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_z_0" valueReference="61" description="virtual sensor: initial torque and command history before the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_capacity" valueReference="62" description="virtual sensor: commands its delay line holds within the last t_d" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="40001"/>
    </ScalarVariable>
    <ScalarVariable name="roll.k1" valueReference="63" description="roll: feedback gain k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.k2" valueReference="64" description="roll: feedback gain k2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="10000.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.k3" valueReference="65" description="roll: feedback gain k3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="-10000.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta0" valueReference="66" description="roll: HOSMDO1 (f1) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta1" valueReference="67" description="roll: HOSMDO1 (f1) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta2" valueReference="68" description="roll: HOSMDO1 (f1) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta3" valueReference="69" description="roll: HOSMDO1 (f1) gain beta3, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.beta0" valueReference="70" description="roll: HOSMDO2 (f2) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.beta1" valueReference="71" description="roll: HOSMDO2 (f2) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.beta2" valueReference="72" description="roll: HOSMDO2 (f2) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.beta0" valueReference="73" description="roll: HOSMDO3 (f3) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.beta1" valueReference="74" description="roll: HOSMDO3 (f3) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.beta2" valueReference="75" description="roll: HOSMDO3 (f3) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.k1" valueReference="76" description="pitch: feedback gain k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.k2" valueReference="77" description="pitch: feedback gain k2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="10000.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.k3" valueReference="78" description="pitch: feedback gain k3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="-10000.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta0" valueReference="79" description="pitch: HOSMDO1 (f1) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta1" valueReference="80" description="pitch: HOSMDO1 (f1) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta2" valueReference="81" description="pitch: HOSMDO1 (f1) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta3" valueReference="82" description="pitch: HOSMDO1 (f1) gain beta3, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.beta0" valueReference="83" description="pitch: HOSMDO2 (f2) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.beta1" valueReference="84" description="pitch: HOSMDO2 (f2) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.beta2" valueReference="85" description="pitch: HOSMDO2 (f2) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.beta0" valueReference="86" description="pitch: HOSMDO3 (f3) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.beta1" valueReference="87" description="pitch: HOSMDO3 (f3) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.beta2" valueReference="88" description="pitch: HOSMDO3 (f3) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.k1" valueReference="89" description="yaw: feedback gain k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.k2" valueReference="90" description="yaw: feedback gain k2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="10000.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.k3" valueReference="91" description="yaw: feedback gain k3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="-10000.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta0" valueReference="92" description="yaw: HOSMDO1 (f1) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta1" valueReference="93" description="yaw: HOSMDO1 (f1) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta2" valueReference="94" description="yaw: HOSMDO1 (f1) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta3" valueReference="95" description="yaw: HOSMDO1 (f1) gain beta3, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.beta0" valueReference="96" description="yaw: HOSMDO2 (f2) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.beta1" valueReference="97" description="yaw: HOSMDO2 (f2) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.beta2" valueReference="98" description="yaw: HOSMDO2 (f2) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.beta0" valueReference="99" description="yaw: HOSMDO3 (f3) gain beta0, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.beta1" valueReference="100" description="yaw: HOSMDO3 (f3) gain beta1, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.beta2" valueReference="101" description="yaw: HOSMDO3 (f3) gain beta2, magnitude" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="1000000.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="102" description="command saturation per axis; 0 means none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
