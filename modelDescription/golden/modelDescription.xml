<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TriWheel" guid="{c77c8961-5eef-b017-b701-b0bc1709cbdf}" description="Walking-mode dynamics of a three-point wheel-legged robot (Antonov &amp; Vorotnikov 2017): prescribed joint motion from a built-in gait, body/foot pose targets or joint-angle targets, floating-base Newton-Euler dynamics with penalty ground contact; outputs joint load torques, platform motion, contact forces and energies." version="0.1.0" license="MIT OR Apache-2.0" generationTool="triwheel 0.1.0 (src/fmi2)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TriWheel" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle calls and their arguments (instantiate, initialise, terminate, reset, FMU state)"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusDiscard" description="Calls that return Discard (integration failures; the run ends at the last successful time)"/>
    <Category name="logStatusError" description="Calls that return Error (wrong state, bad arguments, invalid parameters, model failures)"/>
    <Category name="logStatusFatal" description="Calls that return Fatal (an internal error; the instance is unusable)"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4.6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="1" description="Gravitational acceleration along -z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="platform.mass" valueReference="2" description="Mass of the platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="platform.com.x" valueReference="3" description="Centre of mass of the platform, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.com.y" valueReference="4" description="Centre of mass of the platform, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.com.z" valueReference="5" description="Centre of mass of the platform, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia.xx" valueReference="6" description="Inertia tensor of the platform about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.008537499999999998"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia.yy" valueReference="7" description="Inertia tensor of the platform about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.008537499999999998"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia.zz" valueReference="8" description="Inertia tensor of the platform about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.016874999999999998"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia.xy" valueReference="9" description="Inertia tensor of the platform about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia.xz" valueReference="10" description="Inertia tensor of the platform about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="platform.inertia.yz" valueReference="11" description="Inertia tensor of the platform about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].mount.x" valueReference="12" description="Mount point O_10 of the rear leg in the platform frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].mount.y" valueReference="13" description="Mount point O_10 of the rear leg in the platform frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="1.8369701987210297e-17"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].mount.z" valueReference="14" description="Mount point O_10 of the rear leg in the platform frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].dh.theta_offset" valueReference="15" description="Standard DH parameter theta_offset of the upper link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].dh.d" valueReference="16" description="Standard DH parameter d of the upper link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].dh.a" valueReference="17" description="Standard DH parameter a of the upper link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].dh.alpha" valueReference="18" description="Standard DH parameter alpha of the upper link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].mass" valueReference="19" description="Mass of the upper link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].com.x" valueReference="20" description="Centre of mass of the upper link of the rear leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.025"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].com.y" valueReference="21" description="Centre of mass of the upper link of the rear leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].com.z" valueReference="22" description="Centre of mass of the upper link of the rear leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].inertia.xx" valueReference="23" description="Inertia tensor of the upper link of the rear leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="7.5e-6"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].inertia.yy" valueReference="24" description="Inertia tensor of the upper link of the rear leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000035000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].inertia.zz" valueReference="25" description="Inertia tensor of the upper link of the rear leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000035000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].inertia.xy" valueReference="26" description="Inertia tensor of the upper link of the rear leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].inertia.xz" valueReference="27" description="Inertia tensor of the upper link of the rear leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[1].inertia.yz" valueReference="28" description="Inertia tensor of the upper link of the rear leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].dh.theta_offset" valueReference="29" description="Standard DH parameter theta_offset of the middle link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].dh.d" valueReference="30" description="Standard DH parameter d of the middle link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].dh.a" valueReference="31" description="Standard DH parameter a of the middle link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].dh.alpha" valueReference="32" description="Standard DH parameter alpha of the middle link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].mass" valueReference="33" description="Mass of the middle link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].com.x" valueReference="34" description="Centre of mass of the middle link of the rear leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.06"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].com.y" valueReference="35" description="Centre of mass of the middle link of the rear leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].com.z" valueReference="36" description="Centre of mass of the middle link of the rear leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].inertia.xx" valueReference="37" description="Inertia tensor of the middle link of the rear leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0000125"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].inertia.yy" valueReference="38" description="Inertia tensor of the middle link of the rear leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.00030625"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].inertia.zz" valueReference="39" description="Inertia tensor of the middle link of the rear leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.00030625"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].inertia.xy" valueReference="40" description="Inertia tensor of the middle link of the rear leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].inertia.xz" valueReference="41" description="Inertia tensor of the middle link of the rear leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[2].inertia.yz" valueReference="42" description="Inertia tensor of the middle link of the rear leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].dh.theta_offset" valueReference="43" description="Standard DH parameter theta_offset of the lower link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].dh.d" valueReference="44" description="Standard DH parameter d of the lower link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].dh.a" valueReference="45" description="Standard DH parameter a of the lower link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].dh.alpha" valueReference="46" description="Standard DH parameter alpha of the lower link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].mass" valueReference="47" description="Mass of the lower link of the rear leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].com.x" valueReference="48" description="Centre of mass of the lower link of the rear leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.049999999999999996"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].com.y" valueReference="49" description="Centre of mass of the lower link of the rear leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].com.z" valueReference="50" description="Centre of mass of the lower link of the rear leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].inertia.xx" valueReference="51" description="Inertia tensor of the lower link of the rear leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000032500000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].inertia.yy" valueReference="52" description="Inertia tensor of the lower link of the rear leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0007775"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].inertia.zz" valueReference="53" description="Inertia tensor of the lower link of the rear leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].inertia.xy" valueReference="54" description="Inertia tensor of the lower link of the rear leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].inertia.xz" valueReference="55" description="Inertia tensor of the lower link of the rear leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].link[3].inertia.yz" valueReference="56" description="Inertia tensor of the lower link of the rear leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].mount.x" valueReference="57" description="Mount point O_20 of the left leg in the platform frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0.07500000000000001"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].mount.y" valueReference="58" description="Mount point O_20 of the left leg in the platform frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0.12990381056766578"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].mount.z" valueReference="59" description="Mount point O_20 of the left leg in the platform frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].dh.theta_offset" valueReference="60" description="Standard DH parameter theta_offset of the upper link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].dh.d" valueReference="61" description="Standard DH parameter d of the upper link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].dh.a" valueReference="62" description="Standard DH parameter a of the upper link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].dh.alpha" valueReference="63" description="Standard DH parameter alpha of the upper link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].mass" valueReference="64" description="Mass of the upper link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].com.x" valueReference="65" description="Centre of mass of the upper link of the left leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.025"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].com.y" valueReference="66" description="Centre of mass of the upper link of the left leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].com.z" valueReference="67" description="Centre of mass of the upper link of the left leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].inertia.xx" valueReference="68" description="Inertia tensor of the upper link of the left leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="7.5e-6"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].inertia.yy" valueReference="69" description="Inertia tensor of the upper link of the left leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000035000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].inertia.zz" valueReference="70" description="Inertia tensor of the upper link of the left leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000035000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].inertia.xy" valueReference="71" description="Inertia tensor of the upper link of the left leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].inertia.xz" valueReference="72" description="Inertia tensor of the upper link of the left leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[1].inertia.yz" valueReference="73" description="Inertia tensor of the upper link of the left leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].dh.theta_offset" valueReference="74" description="Standard DH parameter theta_offset of the middle link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].dh.d" valueReference="75" description="Standard DH parameter d of the middle link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].dh.a" valueReference="76" description="Standard DH parameter a of the middle link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].dh.alpha" valueReference="77" description="Standard DH parameter alpha of the middle link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].mass" valueReference="78" description="Mass of the middle link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].com.x" valueReference="79" description="Centre of mass of the middle link of the left leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.06"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].com.y" valueReference="80" description="Centre of mass of the middle link of the left leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].com.z" valueReference="81" description="Centre of mass of the middle link of the left leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].inertia.xx" valueReference="82" description="Inertia tensor of the middle link of the left leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0000125"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].inertia.yy" valueReference="83" description="Inertia tensor of the middle link of the left leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.00030625"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].inertia.zz" valueReference="84" description="Inertia tensor of the middle link of the left leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.00030625"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].inertia.xy" valueReference="85" description="Inertia tensor of the middle link of the left leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].inertia.xz" valueReference="86" description="Inertia tensor of the middle link of the left leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[2].inertia.yz" valueReference="87" description="Inertia tensor of the middle link of the left leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].dh.theta_offset" valueReference="88" description="Standard DH parameter theta_offset of the lower link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].dh.d" valueReference="89" description="Standard DH parameter d of the lower link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].dh.a" valueReference="90" description="Standard DH parameter a of the lower link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].dh.alpha" valueReference="91" description="Standard DH parameter alpha of the lower link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].mass" valueReference="92" description="Mass of the lower link of the left leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].com.x" valueReference="93" description="Centre of mass of the lower link of the left leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.049999999999999996"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].com.y" valueReference="94" description="Centre of mass of the lower link of the left leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].com.z" valueReference="95" description="Centre of mass of the lower link of the left leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].inertia.xx" valueReference="96" description="Inertia tensor of the lower link of the left leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000032500000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].inertia.yy" valueReference="97" description="Inertia tensor of the lower link of the left leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0007775"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].inertia.zz" valueReference="98" description="Inertia tensor of the lower link of the left leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].inertia.xy" valueReference="99" description="Inertia tensor of the lower link of the left leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].inertia.xz" valueReference="100" description="Inertia tensor of the lower link of the left leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].link[3].inertia.yz" valueReference="101" description="Inertia tensor of the lower link of the left leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].mount.x" valueReference="102" description="Mount point O_30 of the right leg in the platform frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0.07500000000000001"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].mount.y" valueReference="103" description="Mount point O_30 of the right leg in the platform frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.12990381056766578"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].mount.z" valueReference="104" description="Mount point O_30 of the right leg in the platform frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].dh.theta_offset" valueReference="105" description="Standard DH parameter theta_offset of the upper link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].dh.d" valueReference="106" description="Standard DH parameter d of the upper link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].dh.a" valueReference="107" description="Standard DH parameter a of the upper link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].dh.alpha" valueReference="108" description="Standard DH parameter alpha of the upper link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].mass" valueReference="109" description="Mass of the upper link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].com.x" valueReference="110" description="Centre of mass of the upper link of the right leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.025"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].com.y" valueReference="111" description="Centre of mass of the upper link of the right leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].com.z" valueReference="112" description="Centre of mass of the upper link of the right leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].inertia.xx" valueReference="113" description="Inertia tensor of the upper link of the right leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="7.5e-6"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].inertia.yy" valueReference="114" description="Inertia tensor of the upper link of the right leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000035000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].inertia.zz" valueReference="115" description="Inertia tensor of the upper link of the right leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000035000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].inertia.xy" valueReference="116" description="Inertia tensor of the upper link of the right leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].inertia.xz" valueReference="117" description="Inertia tensor of the upper link of the right leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[1].inertia.yz" valueReference="118" description="Inertia tensor of the upper link of the right leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].dh.theta_offset" valueReference="119" description="Standard DH parameter theta_offset of the middle link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].dh.d" valueReference="120" description="Standard DH parameter d of the middle link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].dh.a" valueReference="121" description="Standard DH parameter a of the middle link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].dh.alpha" valueReference="122" description="Standard DH parameter alpha of the middle link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].mass" valueReference="123" description="Mass of the middle link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].com.x" valueReference="124" description="Centre of mass of the middle link of the right leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.06"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].com.y" valueReference="125" description="Centre of mass of the middle link of the right leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].com.z" valueReference="126" description="Centre of mass of the middle link of the right leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].inertia.xx" valueReference="127" description="Inertia tensor of the middle link of the right leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0000125"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].inertia.yy" valueReference="128" description="Inertia tensor of the middle link of the right leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.00030625"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].inertia.zz" valueReference="129" description="Inertia tensor of the middle link of the right leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.00030625"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].inertia.xy" valueReference="130" description="Inertia tensor of the middle link of the right leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].inertia.xz" valueReference="131" description="Inertia tensor of the middle link of the right leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[2].inertia.yz" valueReference="132" description="Inertia tensor of the middle link of the right leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].dh.theta_offset" valueReference="133" description="Standard DH parameter theta_offset of the lower link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].dh.d" valueReference="134" description="Standard DH parameter d of the lower link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].dh.a" valueReference="135" description="Standard DH parameter a of the lower link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].dh.alpha" valueReference="136" description="Standard DH parameter alpha of the lower link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].mass" valueReference="137" description="Mass of the lower link of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].com.x" valueReference="138" description="Centre of mass of the lower link of the right leg, x in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="-0.049999999999999996"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].com.y" valueReference="139" description="Centre of mass of the lower link of the right leg, y in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].com.z" valueReference="140" description="Centre of mass of the lower link of the right leg, z in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].inertia.xx" valueReference="141" description="Inertia tensor of the lower link of the right leg about its centre of mass, xx in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000032500000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].inertia.yy" valueReference="142" description="Inertia tensor of the lower link of the right leg about its centre of mass, yy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0007775"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].inertia.zz" valueReference="143" description="Inertia tensor of the lower link of the right leg about its centre of mass, zz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].inertia.xy" valueReference="144" description="Inertia tensor of the lower link of the right leg about its centre of mass, xy in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].inertia.xz" valueReference="145" description="Inertia tensor of the lower link of the right leg about its centre of mass, xz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].link[3].inertia.yz" valueReference="146" description="Inertia tensor of the lower link of the right leg about its centre of mass, yz in its own frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.radius" valueReference="147" description="Wheel radius (contact at the lowest point of the rim; 0 = point foot)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.5" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.mass" valueReference="303" description="Mass of each wheel disc, the part of leg[i].link[3].mass that spins about the axle (joint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="1000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.inertia.axial" valueReference="304" description="Inertia of each wheel disc about its axle (the spin axis, joint 4), part of leg[i].link[3].inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.000045"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.inertia.diametral" valueReference="305" description="Inertia of each wheel disc about a diameter through its centre, part of leg[i].link[3].inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1000" start="0.0000225"/>
    </ScalarVariable>
    <ScalarVariable name="contact.k" valueReference="148" description="Ground stiffness k per foot (paper: Fz = -c1 zdot - k z; hunt_crossley: k delta^n, in N/m^n)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0" max="1000000000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.c1" valueReference="149" description="Ground damping c1 on x and z per foot" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="contact.c2" valueReference="150" description="Ground damping c2 on y per foot" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="contact.no_adhesion" valueReference="151" description="Clamp the normal force to Fz &gt;= 0 (false: the paper&apos;s literal law, the ground may pull)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="contact.ground_height" valueReference="152" description="Height of the ground plane" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.law" valueReference="153" description="Ground contact law (0 = paper, 1 = paper_coulomb, 2 = hunt_crossley)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.mu" valueReference="154" description="Friction coefficient of paper_coulomb and hunt_crossley: |Ft| &lt;= mu Fz" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" max="1000000" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="contact.exponent" valueReference="155" description="Hunt-Crossley exponent n of Fz = k delta^n (1 + 3/2 alpha delta_dot)" causality="parameter" variability="tunable" initial="exact">
      <Real min="1" max="3" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="contact.hc_damping" valueReference="156" description="Hunt-Crossley damping alpha of Fz = k delta^n (1 + 3/2 alpha delta_dot)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/m" min="0" max="10000" start="31.98017229317823"/>
    </ScalarVariable>
    <ScalarVariable name="contact.tangent_axes" valueReference="306" description="Axes of the tangential law (c1, c2): world = the paper&apos;s x, y; wheel = the wheel&apos;s rolling and lateral directions on the ground (0 = world, 1 = wheel)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.rolling_resistance" valueReference="307" description="Rolling-resistance coefficient C_rr: a force C_rr Fz at the wheel centre against its rolling direction" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gait.cycle_period" valueReference="157" description="Period of one walking cycle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.1" max="1000" start="4.6"/>
    </ScalarVariable>
    <ScalarVariable name="gait.swing_duration" valueReference="158" description="Duration of one swing, liftoff to landing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.01" max="1000" start="0.19"/>
    </ScalarVariable>
    <ScalarVariable name="gait.liftoff_speed" valueReference="159" description="Upward speed of the swing foot at the end of its 10 ms push-off ramp (the rim leaves the ground with about this speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="0.5" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="gait.landing_speed" valueReference="160" description="Downward speed of the swing foot&apos;s rim over the ground at the planned touchdown (horizontal speed zero)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="0.5" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="gait.load_time" valueReference="161" description="Time over which a landed leg takes up its load (decelerates from gait.landing_speed to rest)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.005" max="0.5" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="gait.swing_start[1]" valueReference="162" description="Time in the cycle at which swing 1 of gait.leg_order starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="gait.swing_start[2]" valueReference="163" description="Time in the cycle at which swing 2 of gait.leg_order starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="2.204"/>
    </ScalarVariable>
    <ScalarVariable name="gait.swing_start[3]" valueReference="164" description="Time in the cycle at which swing 3 of gait.leg_order starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="4.403"/>
    </ScalarVariable>
    <ScalarVariable name="gait.step_length" valueReference="165" description="Forward advance of each foot per swing (+x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.5" max="0.5" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="gait.step_height" valueReference="166" description="Apex height of the swinging foot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.5" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="gait.body_height" valueReference="167" description="Height of the platform origin above the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gait.stance_radius" valueReference="168" description="Distance of each foot from the platform centre in the initial stance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="gait.leg_order[1]" valueReference="169" description="Leg that makes swing 1 of each cycle (1 rear, 2 left, 3 right)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="gait.leg_order[2]" valueReference="170" description="Leg that makes swing 2 of each cycle (1 rear, 2 left, 3 right)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="gait.leg_order[3]" valueReference="171" description="Leg that makes swing 3 of each cycle (1 rear, 2 left, 3 right)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gait.body_shift" valueReference="172" description="Body shift before a swing, as a fraction of the way from the feet&apos;s centroid to the midpoint of the two stance feet" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="gait.cycles" valueReference="173" description="Number of walking cycles; the robot stands still afterwards" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gait.knee" valueReference="174" description="Knee branch of the closed-form IK (0 = up, 1 = down)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gait.handover" valueReference="497" description="Whether the swing foot hands its load to the stance feet before it lifts (on: no torque jump at the liftoff; off: the paper&apos;s liftoff under load, with the jump of its Fig. 6) (0 = on, 1 = off)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.source" valueReference="175" description="Source of the prescribed joint motion (0 = gait, 1 = pose_targets, 2 = joint_angles, 3 = drive_targets)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.filter_frequency" valueReference="176" description="Natural frequency of the critically damped 2nd-order filter on external targets" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="177" description="Integrator (0 = rosenbrock, 1 = dopri5, 2 = rk4, 3 = ros34pw2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="178" description="Relative tolerance of the adaptive integrators" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol" valueReference="179" description="Absolute tolerance of the adaptive integrators: positions and angles (m, rad), and velocities unless solver.atol_velocity is set" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-15" max="0.1" start="1e-8"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_velocity" valueReference="180" description="Absolute tolerance of the platform&apos;s velocities (m/s, rad/s); 0: solver.atol. 1e-6 takes a third of the right-hand sides on the default ground (torque error 2e-4 N m) but lets the power balance drift to 3e-5 of the integral of |P|" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_force" valueReference="181" description="Absolute tolerance of the platform&apos;s velocities in force units: unless solver.atol_velocity is set they are held to atol_force / c, c the larger of contact.c1 and contact.c2 (6.3e-7 m/s on the default ground); 0: solver.atol" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="1000" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="solver.energy_tol" valueReference="182" description="Rosenbrock methods (ROS34PW2, the triple): largest energy-balance defect of one step (kinetic + potential change minus the work of actuators and ground) per unit of its length; 0: not controlled" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="0.00003"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="183" description="Largest internal step of the adaptive integrators" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="solver.min_step" valueReference="184" description="Smallest internal step before the adaptive integrators fail" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-16" max="0.001" start="1e-13"/>
    </ScalarVariable>
    <ScalarVariable name="solver.switch_step" valueReference="185" description="Longest step the Rosenbrock triple (also ROS34PW2&apos;s steps at grazing feet) accepts across a contact switch whatever its error estimate (0: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.fixed_step" valueReference="186" description="Step of the fixed-step RK4 integrator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.dense_output" valueReference="187" description="Step past output times and interpolate the outputs there (Rosenbrock with the built-in gait; false: land on every output time)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="solver.sliding" valueReference="188" description="ROS34PW2: wheels resting on the ground slide on it (Filippov) instead of chattering across it; far cheaper on stiff ground" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="solver.settle" valueReference="189" description="Start from the static equilibrium on the ground" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.gear_ratio" valueReference="320" description="Gear ratio N of the drives of the upper (1) joints of all legs (motor speed = N qd; 1: direct drive)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="100000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.efficiency" valueReference="321" description="Gearbox efficiency eta of the drives of joint 1: motor torque tau/(N eta) when the motor drives, tau eta/N when the load drives back" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.rotor_inertia" valueReference="322" description="Rotor inertia J_r of the motors of joint 1, motor side (adds J_r N qdd to the motor torque; J_r N^2 reflected to the joint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.peak_torque" valueReference="323" description="Largest |motor torque| of the drives of joint 1; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.rms_torque" valueReference="324" description="Largest RMS motor torque (continuous torque) of the drives of joint 1 over drive.j1.rms_window; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.rms_window" valueReference="325" description="Length of the sliding window of the RMS motor torque of joint 1 (before a window has passed, the RMS is over the time run)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="10000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.max_speed" valueReference="326" description="Largest |motor speed| of the drives of joint 1; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.stall_torque" valueReference="327" description="Torque-speed line of the motors of joint 1: torque available at standstill, falling linearly to 0 at drive.j1.no_load_speed; 0: no line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j1.no_load_speed" valueReference="328" description="Torque-speed line of the motors of joint 1: motor speed at which the torque available falls to 0 (needed when drive.j1.stall_torque is set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.gear_ratio" valueReference="329" description="Gear ratio N of the drives of the middle (2) joints of all legs (motor speed = N qd; 1: direct drive)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="100000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.efficiency" valueReference="330" description="Gearbox efficiency eta of the drives of joint 2: motor torque tau/(N eta) when the motor drives, tau eta/N when the load drives back" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.rotor_inertia" valueReference="331" description="Rotor inertia J_r of the motors of joint 2, motor side (adds J_r N qdd to the motor torque; J_r N^2 reflected to the joint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.peak_torque" valueReference="332" description="Largest |motor torque| of the drives of joint 2; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.rms_torque" valueReference="333" description="Largest RMS motor torque (continuous torque) of the drives of joint 2 over drive.j2.rms_window; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.rms_window" valueReference="334" description="Length of the sliding window of the RMS motor torque of joint 2 (before a window has passed, the RMS is over the time run)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="10000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.max_speed" valueReference="335" description="Largest |motor speed| of the drives of joint 2; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.stall_torque" valueReference="336" description="Torque-speed line of the motors of joint 2: torque available at standstill, falling linearly to 0 at drive.j2.no_load_speed; 0: no line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j2.no_load_speed" valueReference="337" description="Torque-speed line of the motors of joint 2: motor speed at which the torque available falls to 0 (needed when drive.j2.stall_torque is set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.gear_ratio" valueReference="338" description="Gear ratio N of the drives of the lower (3) joints of all legs (motor speed = N qd; 1: direct drive)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="100000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.efficiency" valueReference="339" description="Gearbox efficiency eta of the drives of joint 3: motor torque tau/(N eta) when the motor drives, tau eta/N when the load drives back" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.rotor_inertia" valueReference="340" description="Rotor inertia J_r of the motors of joint 3, motor side (adds J_r N qdd to the motor torque; J_r N^2 reflected to the joint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.peak_torque" valueReference="341" description="Largest |motor torque| of the drives of joint 3; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.rms_torque" valueReference="342" description="Largest RMS motor torque (continuous torque) of the drives of joint 3 over drive.j3.rms_window; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.rms_window" valueReference="343" description="Length of the sliding window of the RMS motor torque of joint 3 (before a window has passed, the RMS is over the time run)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="10000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.max_speed" valueReference="344" description="Largest |motor speed| of the drives of joint 3; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.stall_torque" valueReference="345" description="Torque-speed line of the motors of joint 3: torque available at standstill, falling linearly to 0 at drive.j3.no_load_speed; 0: no line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j3.no_load_speed" valueReference="346" description="Torque-speed line of the motors of joint 3: motor speed at which the torque available falls to 0 (needed when drive.j3.stall_torque is set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.gear_ratio" valueReference="410" description="Gear ratio N of the drives of the wheel (4) joints of all legs (motor speed = N qd; 1: direct drive)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="100000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.efficiency" valueReference="411" description="Gearbox efficiency eta of the drives of joint 4: motor torque tau/(N eta) when the motor drives, tau eta/N when the load drives back" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.rotor_inertia" valueReference="412" description="Rotor inertia J_r of the motors of joint 4, motor side (adds J_r N qdd to the motor torque; J_r N^2 reflected to the joint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.peak_torque" valueReference="413" description="Largest |motor torque| of the drives of joint 4; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.rms_torque" valueReference="414" description="Largest RMS motor torque (continuous torque) of the drives of joint 4 over drive.j4.rms_window; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.rms_window" valueReference="415" description="Length of the sliding window of the RMS motor torque of joint 4 (before a window has passed, the RMS is over the time run)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="10000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.max_speed" valueReference="416" description="Largest |motor speed| of the drives of joint 4; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.stall_torque" valueReference="417" description="Torque-speed line of the motors of joint 4: torque available at standstill, falling linearly to 0 at drive.j4.no_load_speed; 0: no line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.j4.no_load_speed" valueReference="418" description="Torque-speed line of the motors of joint 4: motor speed at which the torque available falls to 0 (needed when drive.j4.stall_torque is set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.kind" valueReference="440" description="Shape of the ground: flat (the plane contact.ground_height), ditch, step or slope, as a profile along terrain.direction, or height_map (terrain.file) (0 = flat, 1 = ditch, 2 = step, 3 = slope, 4 = height_map)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.position" valueReference="441" description="Where the terrain&apos;s feature starts along terrain.direction (the ditch&apos;s near wall, the step&apos;s riser, the slope&apos;s hinge line), from the world origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.direction" valueReference="442" description="Horizontal direction the terrain&apos;s profile runs along, from world x (the ditch is crossed, the step climbed, the slope rises along it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-7" max="7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.width" valueReference="443" description="Ditch: distance between its walls" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.depth" valueReference="444" description="Ditch: depth of its floor below the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.height" valueReference="445" description="Step: rise of the upper level over the lower one (below terrain.edge_radius + terrain.corner_radius the riser is an S of the two arcs)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.edge_radius" valueReference="446" description="Radius of the rounded convex edges (the ditch&apos;s rims, the step&apos;s top edge); positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.corner_radius" valueReference="447" description="Radius of the concave corners (the ditch&apos;s floor corners, the step&apos;s foot); at least wheel.radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.slope" valueReference="448" description="Slope: angle of the plane&apos;s rise along terrain.direction (through contact.ground_height at terrain.position)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="449" description="What the robot does: walk (the paper&apos;s gait, wheels braked) or drive (driving.*: steering by joint 1, wheels rolling) (0 = walk, 1 = drive)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="driving.speed" valueReference="450" description="Cruise speed of the platform origin in the built-in drive plan" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="driving.acceleration" valueReference="451" description="Peak acceleration of the drive plan&apos;s speed ramp (a quintic ramp of 15/8 speed/acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="20" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="driving.start" valueReference="452" description="Time the drive plan&apos;s speed ramp starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="driving.turn_radius" valueReference="453" description="Radius of the platform origin&apos;s circle after the turn (0: straight); must leave the Ackermann centre outside the steered wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="driving.turn_side" valueReference="454" description="Which way the drive plan turns (seen from above, driving forward) (0 = left, 1 = right)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="driving.turn_start" valueReference="455" description="Time the steering into the circle starts (not before the speed ramp ends)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="driving.steer_rate" valueReference="456" description="Largest steering rate |qd1| of the left and right legs while steering into the turn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="driving.ride_q2" valueReference="457" description="Ride posture while driving: joint 2 angle of every leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-10" max="10" start="0.43924762347057134"/>
    </ScalarVariable>
    <ScalarVariable name="driving.ride_q3" valueReference="458" description="Ride posture while driving: joint 3 angle of every leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-10" max="10" start="-2.6419999925476385"/>
    </ScalarVariable>
    <ScalarVariable name="driving.heading" valueReference="459" description="Platform yaw at the start of a drive (its x axis is the direction of travel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="driving.slip_eps" valueReference="460" description="Speed floor eps of the slip ratio (omega r - v) / max(|v|, eps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-6" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="driving.energy_tol" valueReference="461" description="The energy control&apos;s tolerance while driving, in place of solver.energy_tol (sized to the walk&apos;s power flow); 0: not controlled" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="2e-6"/>
    </ScalarVariable>
    <ScalarVariable name="driving.stop_time" valueReference="493" description="How long the braked stop lasts when the host switches a drive to walking (input.mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.05" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="driving.rear_wheel" valueReference="462" description="The rear wheel while driving: free (rolls freely: no longitudinal ground force, the massless-wheel limit) or braked (0 = free, 1 = braked)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.body.x" valueReference="190" description="Target platform origin x, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.body.y" valueReference="191" description="Target platform origin y, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.body.z" valueReference="192" description="Target platform origin z, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="input.body.roll" valueReference="193" description="Target platform roll (Z-Y&apos;-X&apos;&apos; Euler angles); used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.body.pitch" valueReference="194" description="Target platform pitch (Z-Y&apos;-X&apos;&apos; Euler angles); used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.body.yaw" valueReference="195" description="Target platform yaw (Z-Y&apos;-X&apos;&apos; Euler angles); used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[1].x" valueReference="196" description="Target contact point of the rear foot, x, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="-0.22"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[1].y" valueReference="197" description="Target contact point of the rear foot, y, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="2.694222958124177e-17"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[1].z" valueReference="198" description="Target contact point of the rear foot, z, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[2].x" valueReference="199" description="Target contact point of the left foot, x, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0.11000000000000003"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[2].y" valueReference="200" description="Target contact point of the left foot, y, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0.1905255888325765"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[2].z" valueReference="201" description="Target contact point of the left foot, z, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[3].x" valueReference="202" description="Target contact point of the right foot, x, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0.11000000000000003"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[3].y" valueReference="203" description="Target contact point of the right foot, y, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="-0.1905255888325765"/>
    </ScalarVariable>
    <ScalarVariable name="input.foot[3].z" valueReference="204" description="Target contact point of the right foot, z, world; used only when input.source = 1 (pose_targets), through the target filter and the IK" causality="input" variability="continuous">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[1].q[1]" valueReference="205" description="Target angle of joint 1 of the rear leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[1].q[2]" valueReference="206" description="Target angle of joint 2 of the rear leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0.4392476234705716"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[1].q[3]" valueReference="207" description="Target angle of joint 3 of the rear leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="-2.641999992547639"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[2].q[1]" valueReference="208" description="Target angle of joint 1 of the left leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[2].q[2]" valueReference="209" description="Target angle of joint 2 of the left leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0.4392476234705718"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[2].q[3]" valueReference="210" description="Target angle of joint 3 of the left leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="-2.641999992547639"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[3].q[1]" valueReference="211" description="Target angle of joint 1 of the right leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[3].q[2]" valueReference="212" description="Target angle of joint 2 of the right leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="0.4392476234705718"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[3].q[3]" valueReference="213" description="Target angle of joint 3 of the right leg; used only when input.source = 2 (joint_angles), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="-2.641999992547639"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[2].wheel.rate" valueReference="463" description="Target spin rate (joint 4) of the left wheel; used only when input.source = 3 (drive_targets, with mode = drive), through the target filter" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[3].wheel.rate" valueReference="464" description="Target spin rate (joint 4) of the right wheel; used only when input.source = 3 (drive_targets, with mode = drive), through the target filter" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[2].steer" valueReference="465" description="Target steering angle (joint 1, q1) of the left leg; used only when input.source = 3 (drive_targets, with mode = drive), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="-1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="input.leg[3].steer" valueReference="466" description="Target steering angle (joint 1, q1) of the right leg; used only when input.source = 3 (drive_targets, with mode = drive), through the target filter" causality="input" variability="continuous">
      <Real unit="rad" min="-12.566370614359172" max="12.566370614359172" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="input.mode" valueReference="494" description="The mode asked for, honoured at communication points: 0 (as_parameter) keeps the parameter mode, 1 walk, 2 drive. A drive asked to walk brakes (driving.stop_time), turns its legs to the walk&apos;s stance and walks gait.cycles cycles; a walk asked to drive does so after its last landing; input.source = gait only" causality="input" variability="discrete">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].q" valueReference="214" description="Angle of the upper (joint 1, about the platform vertical) joint of the rear leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].qd" valueReference="215" description="Angular velocity of the upper (joint 1, about the platform vertical) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].qdd" valueReference="216" description="Angular acceleration of the upper (joint 1, about the platform vertical) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].tau" valueReference="217" description="Load torque the actuator of the upper (joint 1, about the platform vertical) joint of the rear leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].q" valueReference="218" description="Angle of the middle (joint 2) joint of the rear leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].qd" valueReference="219" description="Angular velocity of the middle (joint 2) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].qdd" valueReference="220" description="Angular acceleration of the middle (joint 2) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].tau" valueReference="221" description="Load torque the actuator of the middle (joint 2) joint of the rear leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].q" valueReference="222" description="Angle of the lower (joint 3) joint of the rear leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].qd" valueReference="223" description="Angular velocity of the lower (joint 3) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].qdd" valueReference="224" description="Angular acceleration of the lower (joint 3) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].tau" valueReference="225" description="Load torque the actuator of the lower (joint 3) joint of the rear leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].q" valueReference="226" description="Angle of the upper (joint 1, about the platform vertical) joint of the left leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].qd" valueReference="227" description="Angular velocity of the upper (joint 1, about the platform vertical) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].qdd" valueReference="228" description="Angular acceleration of the upper (joint 1, about the platform vertical) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].tau" valueReference="229" description="Load torque the actuator of the upper (joint 1, about the platform vertical) joint of the left leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].q" valueReference="230" description="Angle of the middle (joint 2) joint of the left leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].qd" valueReference="231" description="Angular velocity of the middle (joint 2) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].qdd" valueReference="232" description="Angular acceleration of the middle (joint 2) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].tau" valueReference="233" description="Load torque the actuator of the middle (joint 2) joint of the left leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].q" valueReference="234" description="Angle of the lower (joint 3) joint of the left leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].qd" valueReference="235" description="Angular velocity of the lower (joint 3) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].qdd" valueReference="236" description="Angular acceleration of the lower (joint 3) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].tau" valueReference="237" description="Load torque the actuator of the lower (joint 3) joint of the left leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].q" valueReference="238" description="Angle of the upper (joint 1, about the platform vertical) joint of the right leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].qd" valueReference="239" description="Angular velocity of the upper (joint 1, about the platform vertical) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].qdd" valueReference="240" description="Angular acceleration of the upper (joint 1, about the platform vertical) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].tau" valueReference="241" description="Load torque the actuator of the upper (joint 1, about the platform vertical) joint of the right leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].q" valueReference="242" description="Angle of the middle (joint 2) joint of the right leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].qd" valueReference="243" description="Angular velocity of the middle (joint 2) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].qdd" valueReference="244" description="Angular acceleration of the middle (joint 2) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].tau" valueReference="245" description="Load torque the actuator of the middle (joint 2) joint of the right leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].q" valueReference="246" description="Angle of the lower (joint 3) joint of the right leg (continuous, not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].qd" valueReference="247" description="Angular velocity of the lower (joint 3) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].qdd" valueReference="248" description="Angular acceleration of the lower (joint 3) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].tau" valueReference="249" description="Load torque the actuator of the lower (joint 3) joint of the right leg must provide (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="body.x" valueReference="250" description="Platform origin x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.y" valueReference="251" description="Platform origin y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="252" description="Platform origin z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="253" description="Platform roll psi (Z-Y&apos;-X&apos;&apos; Euler angles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="254" description="Platform pitch theta (Z-Y&apos;-X&apos;&apos; Euler angles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.yaw" valueReference="255" description="Platform yaw phi (Z-Y&apos;-X&apos;&apos; Euler angles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.vx" valueReference="256" description="Platform origin velocity x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.vy" valueReference="257" description="Platform origin velocity y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.vz" valueReference="258" description="Platform origin velocity z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.wx" valueReference="259" description="Platform angular velocity x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.wy" valueReference="260" description="Platform angular velocity y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.wz" valueReference="261" description="Platform angular velocity z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].foot.x" valueReference="262" description="Contact point (lowest wheel-rim point) of the rear leg, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].foot.y" valueReference="263" description="Contact point (lowest wheel-rim point) of the rear leg, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].foot.z" valueReference="264" description="Contact point (lowest wheel-rim point) of the rear leg, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].contact.fx" valueReference="265" description="Ground force on the rear wheel, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].contact.fy" valueReference="266" description="Ground force on the rear wheel, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].contact.fz" valueReference="267" description="Ground force on the rear wheel, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].foot.x" valueReference="268" description="Contact point (lowest wheel-rim point) of the left leg, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].foot.y" valueReference="269" description="Contact point (lowest wheel-rim point) of the left leg, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].foot.z" valueReference="270" description="Contact point (lowest wheel-rim point) of the left leg, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].contact.fx" valueReference="271" description="Ground force on the left wheel, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].contact.fy" valueReference="272" description="Ground force on the left wheel, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].contact.fz" valueReference="273" description="Ground force on the left wheel, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].foot.x" valueReference="274" description="Contact point (lowest wheel-rim point) of the right leg, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].foot.y" valueReference="275" description="Contact point (lowest wheel-rim point) of the right leg, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].foot.z" valueReference="276" description="Contact point (lowest wheel-rim point) of the right leg, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].contact.fx" valueReference="277" description="Ground force on the right wheel, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].contact.fy" valueReference="278" description="Ground force on the right wheel, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].contact.fz" valueReference="279" description="Ground force on the right wheel, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].contact.penetration" valueReference="280" description="Depth of the rear contact point below the ground (0 when above)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].contact.slip" valueReference="281" description="Horizontal speed of the rear contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].contact.penetration" valueReference="282" description="Depth of the left contact point below the ground (0 when above)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].contact.slip" valueReference="283" description="Horizontal speed of the left contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].contact.penetration" valueReference="284" description="Depth of the right contact point below the ground (0 when above)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].contact.slip" valueReference="285" description="Horizontal speed of the right contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="s12" valueReference="286" description="Distance between the contact points of the rear and left feet" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="s13" valueReference="287" description="Distance between the contact points of the rear and right feet" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com.x" valueReference="288" description="Centre of mass of the whole robot, x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com.y" valueReference="289" description="Centre of mass of the whole robot, y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com.z" valueReference="290" description="Centre of mass of the whole robot, z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="291" description="Kinetic energy of the whole robot" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="292" description="Gravitational potential energy (zero at z = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.contact" valueReference="293" description="Energy stored in the ground, the law&apos;s elastic potential summed over the feet (k z^2 / 2; Hunt-Crossley k delta^(n+1) / (n+1))" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.actuators" valueReference="294" description="Sum of tau * qd over the nine leg joints and the three wheels" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.contact" valueReference="295" description="Sum of F . v over the contact points" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="work.actuators" valueReference="296" description="Time integral of power.actuators since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.contact" valueReference="297" description="Time integral of power.contact since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="gait.phase" valueReference="298" description="Fraction of the current walking cycle (0 after the last cycle)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="gait.swing_leg" valueReference="299" description="Leg in swing in the plan (1 rear, 2 left, 3 right; 0 when all stand)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].contact.active" valueReference="300" description="The rear wheel touches the ground" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].contact.active" valueReference="301" description="The left wheel touches the ground" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].contact.active" valueReference="302" description="The right wheel touches the ground" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.q" valueReference="308" description="Spin angle of the rear wheel about its axle relative to the lower link (joint 4; a freely rolling wheel&apos;s from its rolling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.qd" valueReference="309" description="Spin rate of the rear wheel relative to the lower link (0: braked; a freely rolling wheel&apos;s rolls it without slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.qdd" valueReference="310" description="Spin acceleration of the rear wheel relative to the lower link" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.tau" valueReference="311" description="Load torque about the axle of the rear wheel: the drive&apos;s torque, or the brake&apos;s while braked" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.q" valueReference="312" description="Spin angle of the left wheel about its axle relative to the lower link (joint 4; a freely rolling wheel&apos;s from its rolling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.qd" valueReference="313" description="Spin rate of the left wheel relative to the lower link (0: braked; a freely rolling wheel&apos;s rolls it without slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.qdd" valueReference="314" description="Spin acceleration of the left wheel relative to the lower link" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.tau" valueReference="315" description="Load torque about the axle of the left wheel: the drive&apos;s torque, or the brake&apos;s while braked" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.q" valueReference="316" description="Spin angle of the right wheel about its axle relative to the lower link (joint 4; a freely rolling wheel&apos;s from its rolling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.qd" valueReference="317" description="Spin rate of the right wheel relative to the lower link (0: braked; a freely rolling wheel&apos;s rolls it without slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.qdd" valueReference="318" description="Spin acceleration of the right wheel relative to the lower link" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.tau" valueReference="319" description="Load torque about the axle of the right wheel: the drive&apos;s torque, or the brake&apos;s while braked" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.tau" valueReference="347" description="Motor torque of the upper (joint 1, about the platform vertical) joint of the rear leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.speed" valueReference="348" description="Motor speed N qd of the upper (joint 1, about the platform vertical) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.margin_peak" valueReference="349" description="drive.j1.peak_torque - |motor torque| of the upper (joint 1, about the platform vertical) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.margin_rms" valueReference="350" description="drive.j1.rms_torque - RMS motor torque over drive.j1.rms_window, upper (joint 1, about the platform vertical) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.margin_speed" valueReference="351" description="drive.j1.max_speed - |motor speed| of the upper (joint 1, about the platform vertical) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.margin_line" valueReference="352" description="Torque the torque-speed line allows at the motor speed - |motor torque|, upper (joint 1, about the platform vertical) joint of the rear leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[1].motor.over_limit" valueReference="353" description="A limit of the drive of the upper (joint 1, about the platform vertical) joint of the rear leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.tau" valueReference="354" description="Motor torque of the middle (joint 2) joint of the rear leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.speed" valueReference="355" description="Motor speed N qd of the middle (joint 2) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.margin_peak" valueReference="356" description="drive.j2.peak_torque - |motor torque| of the middle (joint 2) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.margin_rms" valueReference="357" description="drive.j2.rms_torque - RMS motor torque over drive.j2.rms_window, middle (joint 2) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.margin_speed" valueReference="358" description="drive.j2.max_speed - |motor speed| of the middle (joint 2) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.margin_line" valueReference="359" description="Torque the torque-speed line allows at the motor speed - |motor torque|, middle (joint 2) joint of the rear leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[2].motor.over_limit" valueReference="360" description="A limit of the drive of the middle (joint 2) joint of the rear leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.tau" valueReference="361" description="Motor torque of the lower (joint 3) joint of the rear leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.speed" valueReference="362" description="Motor speed N qd of the lower (joint 3) joint of the rear leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.margin_peak" valueReference="363" description="drive.j3.peak_torque - |motor torque| of the lower (joint 3) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.margin_rms" valueReference="364" description="drive.j3.rms_torque - RMS motor torque over drive.j3.rms_window, lower (joint 3) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.margin_speed" valueReference="365" description="drive.j3.max_speed - |motor speed| of the lower (joint 3) joint of the rear leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.margin_line" valueReference="366" description="Torque the torque-speed line allows at the motor speed - |motor torque|, lower (joint 3) joint of the rear leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].joint[3].motor.over_limit" valueReference="367" description="A limit of the drive of the lower (joint 3) joint of the rear leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.tau" valueReference="368" description="Motor torque of the upper (joint 1, about the platform vertical) joint of the left leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.speed" valueReference="369" description="Motor speed N qd of the upper (joint 1, about the platform vertical) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.margin_peak" valueReference="370" description="drive.j1.peak_torque - |motor torque| of the upper (joint 1, about the platform vertical) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.margin_rms" valueReference="371" description="drive.j1.rms_torque - RMS motor torque over drive.j1.rms_window, upper (joint 1, about the platform vertical) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.margin_speed" valueReference="372" description="drive.j1.max_speed - |motor speed| of the upper (joint 1, about the platform vertical) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.margin_line" valueReference="373" description="Torque the torque-speed line allows at the motor speed - |motor torque|, upper (joint 1, about the platform vertical) joint of the left leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[1].motor.over_limit" valueReference="374" description="A limit of the drive of the upper (joint 1, about the platform vertical) joint of the left leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.tau" valueReference="375" description="Motor torque of the middle (joint 2) joint of the left leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.speed" valueReference="376" description="Motor speed N qd of the middle (joint 2) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.margin_peak" valueReference="377" description="drive.j2.peak_torque - |motor torque| of the middle (joint 2) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.margin_rms" valueReference="378" description="drive.j2.rms_torque - RMS motor torque over drive.j2.rms_window, middle (joint 2) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.margin_speed" valueReference="379" description="drive.j2.max_speed - |motor speed| of the middle (joint 2) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.margin_line" valueReference="380" description="Torque the torque-speed line allows at the motor speed - |motor torque|, middle (joint 2) joint of the left leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[2].motor.over_limit" valueReference="381" description="A limit of the drive of the middle (joint 2) joint of the left leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.tau" valueReference="382" description="Motor torque of the lower (joint 3) joint of the left leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.speed" valueReference="383" description="Motor speed N qd of the lower (joint 3) joint of the left leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.margin_peak" valueReference="384" description="drive.j3.peak_torque - |motor torque| of the lower (joint 3) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.margin_rms" valueReference="385" description="drive.j3.rms_torque - RMS motor torque over drive.j3.rms_window, lower (joint 3) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.margin_speed" valueReference="386" description="drive.j3.max_speed - |motor speed| of the lower (joint 3) joint of the left leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.margin_line" valueReference="387" description="Torque the torque-speed line allows at the motor speed - |motor torque|, lower (joint 3) joint of the left leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].joint[3].motor.over_limit" valueReference="388" description="A limit of the drive of the lower (joint 3) joint of the left leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.tau" valueReference="389" description="Motor torque of the upper (joint 1, about the platform vertical) joint of the right leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.speed" valueReference="390" description="Motor speed N qd of the upper (joint 1, about the platform vertical) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.margin_peak" valueReference="391" description="drive.j1.peak_torque - |motor torque| of the upper (joint 1, about the platform vertical) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.margin_rms" valueReference="392" description="drive.j1.rms_torque - RMS motor torque over drive.j1.rms_window, upper (joint 1, about the platform vertical) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.margin_speed" valueReference="393" description="drive.j1.max_speed - |motor speed| of the upper (joint 1, about the platform vertical) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.margin_line" valueReference="394" description="Torque the torque-speed line allows at the motor speed - |motor torque|, upper (joint 1, about the platform vertical) joint of the right leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[1].motor.over_limit" valueReference="395" description="A limit of the drive of the upper (joint 1, about the platform vertical) joint of the right leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.tau" valueReference="396" description="Motor torque of the middle (joint 2) joint of the right leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.speed" valueReference="397" description="Motor speed N qd of the middle (joint 2) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.margin_peak" valueReference="398" description="drive.j2.peak_torque - |motor torque| of the middle (joint 2) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.margin_rms" valueReference="399" description="drive.j2.rms_torque - RMS motor torque over drive.j2.rms_window, middle (joint 2) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.margin_speed" valueReference="400" description="drive.j2.max_speed - |motor speed| of the middle (joint 2) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.margin_line" valueReference="401" description="Torque the torque-speed line allows at the motor speed - |motor torque|, middle (joint 2) joint of the right leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[2].motor.over_limit" valueReference="402" description="A limit of the drive of the middle (joint 2) joint of the right leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.tau" valueReference="403" description="Motor torque of the lower (joint 3) joint of the right leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.speed" valueReference="404" description="Motor speed N qd of the lower (joint 3) joint of the right leg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.margin_peak" valueReference="405" description="drive.j3.peak_torque - |motor torque| of the lower (joint 3) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.margin_rms" valueReference="406" description="drive.j3.rms_torque - RMS motor torque over drive.j3.rms_window, lower (joint 3) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.margin_speed" valueReference="407" description="drive.j3.max_speed - |motor speed| of the lower (joint 3) joint of the right leg (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.margin_line" valueReference="408" description="Torque the torque-speed line allows at the motor speed - |motor torque|, lower (joint 3) joint of the right leg (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].joint[3].motor.over_limit" valueReference="409" description="A limit of the drive of the lower (joint 3) joint of the right leg was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.tau" valueReference="419" description="Motor torque of the rear wheel&apos;s drive (joint 4): tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.speed" valueReference="420" description="Motor speed N qd of the rear wheel&apos;s drive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.margin_peak" valueReference="421" description="drive.j4.peak_torque - |motor torque| of the rear wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.margin_rms" valueReference="422" description="drive.j4.rms_torque - RMS motor torque over drive.j4.rms_window, rear wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.margin_speed" valueReference="423" description="drive.j4.max_speed - |motor speed| of the rear wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.margin_line" valueReference="424" description="Torque the torque-speed line allows at the motor speed - |motor torque|, rear wheel&apos;s drive (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.motor.over_limit" valueReference="425" description="A limit of the rear wheel&apos;s drive was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.tau" valueReference="426" description="Motor torque of the left wheel&apos;s drive (joint 4): tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.speed" valueReference="427" description="Motor speed N qd of the left wheel&apos;s drive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.margin_peak" valueReference="428" description="drive.j4.peak_torque - |motor torque| of the left wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.margin_rms" valueReference="429" description="drive.j4.rms_torque - RMS motor torque over drive.j4.rms_window, left wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.margin_speed" valueReference="430" description="drive.j4.max_speed - |motor speed| of the left wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.margin_line" valueReference="431" description="Torque the torque-speed line allows at the motor speed - |motor torque|, left wheel&apos;s drive (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.motor.over_limit" valueReference="432" description="A limit of the left wheel&apos;s drive was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.tau" valueReference="433" description="Motor torque of the right wheel&apos;s drive (joint 4): tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.speed" valueReference="434" description="Motor speed N qd of the right wheel&apos;s drive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.margin_peak" valueReference="435" description="drive.j4.peak_torque - |motor torque| of the right wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.margin_rms" valueReference="436" description="drive.j4.rms_torque - RMS motor torque over drive.j4.rms_window, right wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.margin_speed" valueReference="437" description="drive.j4.max_speed - |motor speed| of the right wheel&apos;s drive (0 when no limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.margin_line" valueReference="438" description="Torque the torque-speed line allows at the motor speed - |motor torque|, right wheel&apos;s drive (0 when no line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.motor.over_limit" valueReference="439" description="A limit of the right wheel&apos;s drive was exceeded at an accepted integrator step since the start (latched), or is now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.force_long" valueReference="467" description="Ground force on the rear wheel along its rolling direction e_long (turned to the platform&apos;s +x side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.force_lat" valueReference="468" description="Ground force on the rear wheel along e_lat = z x e_long (to the left of its rolling direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.force_normal" valueReference="469" description="Normal ground force on the rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.slip_velocity" valueReference="470" description="Velocity of the rear wheel&apos;s rim point at the contact along e_long (0 when it rolls without slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.slip_ratio" valueReference="471" description="Slip ratio of the rear wheel, (omega r - v) / max(|v|, driving.slip_eps) along e_long (positive driving)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.slip_angle" valueReference="472" description="Slip angle of the rear wheel: from e_long to the hub&apos;s velocity, positive to the left (atan2(v_lat, max(|v_long|, driving.slip_eps)))" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[1].wheel.power" valueReference="473" description="Power of the rear wheel&apos;s drive, tau4 qd4 (0 for a freely rolling wheel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.force_long" valueReference="474" description="Ground force on the left wheel along its rolling direction e_long (turned to the platform&apos;s +x side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.force_lat" valueReference="475" description="Ground force on the left wheel along e_lat = z x e_long (to the left of its rolling direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.force_normal" valueReference="476" description="Normal ground force on the left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.slip_velocity" valueReference="477" description="Velocity of the left wheel&apos;s rim point at the contact along e_long (0 when it rolls without slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.slip_ratio" valueReference="478" description="Slip ratio of the left wheel, (omega r - v) / max(|v|, driving.slip_eps) along e_long (positive driving)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.slip_angle" valueReference="479" description="Slip angle of the left wheel: from e_long to the hub&apos;s velocity, positive to the left (atan2(v_lat, max(|v_long|, driving.slip_eps)))" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[2].wheel.power" valueReference="480" description="Power of the left wheel&apos;s drive, tau4 qd4 (0 for a freely rolling wheel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.force_long" valueReference="481" description="Ground force on the right wheel along its rolling direction e_long (turned to the platform&apos;s +x side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.force_lat" valueReference="482" description="Ground force on the right wheel along e_lat = z x e_long (to the left of its rolling direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.force_normal" valueReference="483" description="Normal ground force on the right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.slip_velocity" valueReference="484" description="Velocity of the right wheel&apos;s rim point at the contact along e_long (0 when it rolls without slip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.slip_ratio" valueReference="485" description="Slip ratio of the right wheel, (omega r - v) / max(|v|, driving.slip_eps) along e_long (positive driving)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.slip_angle" valueReference="486" description="Slip angle of the right wheel: from e_long to the hub&apos;s velocity, positive to the left (atan2(v_lat, max(|v_long|, driving.slip_eps)))" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="leg[3].wheel.power" valueReference="487" description="Power of the right wheel&apos;s drive, tau4 qd4 (0 for a freely rolling wheel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="body.speed" valueReference="488" description="Horizontal speed of the platform origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="plan.speed" valueReference="489" description="The drive plan&apos;s platform speed (its kinematic, rolling prediction; 0 when walking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="plan.yaw_rate" valueReference="490" description="The drive plan&apos;s yaw rate (its kinematic, rolling prediction, to compare with body.wz; 0 when walking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="travel.path_length" valueReference="491" description="Length of the platform origin&apos;s horizontal path since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="travel.cost_of_transport" valueReference="492" description="Cost of transport since the start: work.actuators / (m g travel.path_length) (0 before 1 mm of travel)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode.stage" valueReference="495" description="What the robot is doing: 0 walking (or standing, or following targets), 1 driving, 2 braking to walk, 3 turning its legs between the modes (input.mode)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="terrain.file" valueReference="496" description="Height map file for terrain.kind = height_map (CSV: a header x0, y0, spacing in m, then rows of heights in m, row j at y = y0 + j*spacing, column i at x = x0 + i*spacing); absolute or relative to the FMU&apos;s resources directory; empty for none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies="257 258 259 260 261 262 263 264 265 272"/>
      <Unknown index="289" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies="257 258 259 260 261 262 263 264 265 273"/>
      <Unknown index="293" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies="257 258 259 260 261 262 263 264 265 274"/>
      <Unknown index="297" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies="257 258 259 260 261 262 266 267 268 275 283"/>
      <Unknown index="301" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies="257 258 259 260 261 262 266 267 268 276"/>
      <Unknown index="305" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies="257 258 259 260 261 262 266 267 268 277"/>
      <Unknown index="309" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies="257 258 259 260 261 262 269 270 271 278 284"/>
      <Unknown index="313" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies="257 258 259 260 261 262 269 270 271 279"/>
      <Unknown index="317" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies="257 258 259 260 261 262 269 270 271 280"/>
      <Unknown index="321" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="387" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="390" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="393" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="394" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="397" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="400" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="401" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="404" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="407" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="408" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="411" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="414" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="415" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="418" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="421" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="422" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="425" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="428" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="429" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="432" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="435" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="436" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="439" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="442" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="443" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="446" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="449" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="450" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="453" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="456" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="457" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="460" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="463" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="464" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="467" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="470" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies="257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284"/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
