<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HosmdoAttitudeController" guid="{0ecf2c8a-5914-58d4-834e-37d65a2fd744}" description="Quadrotor attitude controller with high-order sliding-mode disturbance observers and actuator dynamics (FOPTD), sampled at the communication points" version="0.1.0" generationTool="fmi2-export (Rust)" variableNamingConvention="structured">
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
    <SimpleType name="GainRule" description="How the observers&apos; betas are chosen">
      <Enumeration>
        <Item name="table" value="1" description="the betas as given (Table 1 by default)"/>
        <Item name="levant" value="2" description="Levant&apos;s coefficients scaled by each observer&apos;s bound L: beta_i = lambda_i L^((i+1)/(n+1)); the given betas are not used"/>
        <Item name="scaled" value="3" description="the given betas as the coefficients, scaled by each observer&apos;s bound L the same way"/>
        <Item name="adaptive" value="4" description="as scaled at the start; then each bound moves online between L and L_max so that the observer&apos;s filtered switching value settles at adaptive.target"/>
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
    <ScalarVariable name="gain_rule" valueReference="103" description="how the betas are chosen" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="GainRule" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.L" valueReference="104" description="roll: HOSMDO1 bound L on |f1&apos;&apos;&apos;|, rad/s4 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.L" valueReference="105" description="roll: HOSMDO2 bound L on |f2&apos;&apos;|, N.m/s2 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.L" valueReference="106" description="roll: HOSMDO3 bound L on |f3&apos;&apos;|, N.m/s2 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.L" valueReference="107" description="pitch: HOSMDO1 bound L on |f1&apos;&apos;&apos;|, rad/s4 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.L" valueReference="108" description="pitch: HOSMDO2 bound L on |f2&apos;&apos;|, N.m/s2 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.L" valueReference="109" description="pitch: HOSMDO3 bound L on |f3&apos;&apos;|, N.m/s2 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.L" valueReference="110" description="yaw: HOSMDO1 bound L on |f1&apos;&apos;&apos;|, rad/s4 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.L" valueReference="111" description="yaw: HOSMDO2 bound L on |f2&apos;&apos;|, N.m/s2 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.L" valueReference="112" description="yaw: HOSMDO3 bound L on |f3&apos;&apos;|, N.m/s2 (gain_rule levant or scaled)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta0_used" valueReference="113" description="roll: HOSMDO1 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta1_used" valueReference="114" description="roll: HOSMDO1 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta2_used" valueReference="115" description="roll: HOSMDO1 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.beta3_used" valueReference="116" description="roll: HOSMDO1 gain beta3 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.beta0_used" valueReference="117" description="roll: HOSMDO2 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.beta1_used" valueReference="118" description="roll: HOSMDO2 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.beta2_used" valueReference="119" description="roll: HOSMDO2 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.beta0_used" valueReference="120" description="roll: HOSMDO3 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.beta1_used" valueReference="121" description="roll: HOSMDO3 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.beta2_used" valueReference="122" description="roll: HOSMDO3 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta0_used" valueReference="123" description="pitch: HOSMDO1 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta1_used" valueReference="124" description="pitch: HOSMDO1 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta2_used" valueReference="125" description="pitch: HOSMDO1 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.beta3_used" valueReference="126" description="pitch: HOSMDO1 gain beta3 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.beta0_used" valueReference="127" description="pitch: HOSMDO2 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.beta1_used" valueReference="128" description="pitch: HOSMDO2 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.beta2_used" valueReference="129" description="pitch: HOSMDO2 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.beta0_used" valueReference="130" description="pitch: HOSMDO3 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.beta1_used" valueReference="131" description="pitch: HOSMDO3 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.beta2_used" valueReference="132" description="pitch: HOSMDO3 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta0_used" valueReference="133" description="yaw: HOSMDO1 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta1_used" valueReference="134" description="yaw: HOSMDO1 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta2_used" valueReference="135" description="yaw: HOSMDO1 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.beta3_used" valueReference="136" description="yaw: HOSMDO1 gain beta3 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.beta0_used" valueReference="137" description="yaw: HOSMDO2 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.beta1_used" valueReference="138" description="yaw: HOSMDO2 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.beta2_used" valueReference="139" description="yaw: HOSMDO2 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.beta0_used" valueReference="140" description="yaw: HOSMDO3 gain beta0 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.beta1_used" valueReference="141" description="yaw: HOSMDO3 gain beta1 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.beta2_used" valueReference="142" description="yaw: HOSMDO3 gain beta2 in use, after gain_rule (adaptive: as adapted up to the last step)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo1.L_max" valueReference="143" description="roll: HOSMDO1 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo2.L_max" valueReference="144" description="roll: HOSMDO2 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll.hosmdo3.L_max" valueReference="145" description="roll: HOSMDO3 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo1.L_max" valueReference="146" description="pitch: HOSMDO1 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo2.L_max" valueReference="147" description="pitch: HOSMDO2 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.hosmdo3.L_max" valueReference="148" description="pitch: HOSMDO3 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo1.L_max" valueReference="149" description="yaw: HOSMDO1 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo2.L_max" valueReference="150" description="yaw: HOSMDO2 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw.hosmdo3.L_max" valueReference="151" description="yaw: HOSMDO3 ceiling of the bound L (gain_rule adaptive, which starts at L and adapts between L and L_max; at or below L: L fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000001" max="900000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="adaptive.time_constant" valueReference="152" description="gain_rule adaptive: time constant of the filter on each observer&apos;s switching value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="adaptive.target" valueReference="153" description="gain_rule adaptive: the filtered switching value&apos;s magnitude each bound settles at (share of the top gain in use)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="0.99" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="adaptive.rate" valueReference="154" description="gain_rule adaptive: log-rate of each bound per unit of deficit (0 freezes the bounds)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="2.0"/>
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
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="114" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="115" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="116" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="117" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="118" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="119" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="120" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="121" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="122" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="123" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="124" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="125" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="126" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="127" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="128" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="129" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="130" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="131" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="132" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="133" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="134" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="135" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="136" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="137" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="138" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="139" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="140" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="141" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="142" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
      <Unknown index="143" dependencies="52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 144 145 146 147 148 149 150 151 152 153 154 155"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
