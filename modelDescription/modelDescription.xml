<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="KayakErgometer" guid="{fd6f49b5-3fcb-5565-bc7c-af1acf532e62}" description="Paddling on a kayak ergometer with a sliding seat-footrest trolley and an air brake (Begon &amp; Sardain): prescribed kinematic tasks, inverse kinematics, trolley and air-brake dynamics with freewheel mode switches, inverse dynamics" generationTool="kayak_ergometer 0.6.0" version="0.6.0" variableNamingConvention="structured" numberOfEventIndicators="3">
  <ModelExchange modelIdentifier="KayakErgometer" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="KayakErgometer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/min">
      <BaseUnit s="-1" factor="0.016666666666666666"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="N/m3">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="rev">
      <BaseUnit rad="1" factor="6.283185307179586"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Air-brake mode switches located inside fmi2DoStep or applied by fmi2NewDiscreteStates (time, modes)"/>
    <Category name="logStatusWarning" description="Warnings: unreachable task, inverse-kinematics branch jump, rope slack, seat lift, rail travel, fallbacks"/>
    <Category name="logStatusError" description="Errors: illegal calls, invalid values, failed steps (always reported)"/>
    <Category name="logAll" description="A trace of the main FMI calls; naming it in fmi2SetDebugLogging switches every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="task.paddle.x" valueReference="1" description="Paddle middle position x in the trolley frame T (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="m" start="0.41"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="task.paddle.y" valueReference="2" description="Paddle middle position y in the trolley frame T (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="task.paddle.z" valueReference="3" description="Paddle middle position z in the trolley frame T (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="m" start="0.45999999999999996"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="task.paddle.azimuth" valueReference="4" description="Paddle azimuth psi (positive: right tip forward) (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="task.paddle.elevation" valueReference="5" description="Paddle elevation theta (positive: right tip up) (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.2"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="task.pelvis.rotation" valueReference="6" description="Pelvis axial rotation q1 (positive about +z) (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.17"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="task.thorax.rotation" valueReference="7" description="Thorax axial rotation q10 (positive about +z) (used when task.source = 1, External; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.35"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="athlete.mass" valueReference="1000" description="Body mass (de Leva 1996 segment masses scale with it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="75.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="athlete.stature" valueReference="1001" description="Stature (de Leva segment lengths scale with stature / reference stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.8"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="athlete.female" valueReference="1002" description="Sex selecting the de Leva column (false: male)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="athlete.length.head" valueReference="1003" description="Head length VERT-MIDG (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="athlete.length.upperTrunk" valueReference="1004" description="Upper trunk length SUPR-XYPH (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="athlete.length.middleTrunk" valueReference="1005" description="Middle trunk length XYPH-OMPH (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="athlete.length.lowerTrunk" valueReference="1006" description="Lower trunk (pelvis) length OMPH-MIDH (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="athlete.length.upperArm" valueReference="1007" description="Upper arm length SJC-EJC (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="athlete.length.forearm" valueReference="1008" description="Forearm length EJC-WJC (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="athlete.length.hand" valueReference="1009" description="Hand length WJC-MET3 (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="athlete.length.thigh" valueReference="1010" description="Thigh length HJC-KJC (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="athlete.length.shank" valueReference="1011" description="Shank length KJC-LMAL (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="athlete.length.foot" valueReference="1012" description="Foot length HEEL-TTIP (0: de Leva mean length scaled by stature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="geometry.hipHalfWidth" valueReference="1100" description="Half distance between the hip joint centres (pelvis frame y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="geometry.lumbarHeight" valueReference="1101" description="Height of the lumbar joint above the mid-hip point (pelvis frame z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="geometry.shoulderHalfWidth" valueReference="1102" description="Half distance between the shoulder joint centres (thorax frame y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.19"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="geometry.shoulderHeight" valueReference="1103" description="Height of the shoulder joint centres above the lumbar joint (thorax frame z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="geometry.neckHeight" valueReference="1104" description="Height of the neck base (head MIDG point) above the shoulder line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="geometry.seatZ" valueReference="1105" description="Seat contact point S below the mid-hip point (pelvis frame z, negative down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.08"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="geometry.footrest.x" valueReference="1106" description="Footrest: ankle joint centre x in T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.72"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="geometry.footrest.halfWidth" valueReference="1107" description="Footrest: ankle joint centre |y| in T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="geometry.footrest.z" valueReference="1108" description="Footrest: ankle joint centre z in T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.12"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="geometry.heelX" valueReference="1109" description="Heel position relative to the ankle joint centre along the foot (negative: behind)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.05"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="geometry.heelZ" valueReference="1110" description="Heel position below the ankle joint centre (negative: below)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.06"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="paddle.length" valueReference="1111" description="Paddle tip-to-tip length (Begon&apos;s thesis Tab 2.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.645"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="paddle.gripHalfSpacing" valueReference="1112" description="Distance of each grip from the paddle middle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.32"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="paddle.gripPalmOffset" valueReference="1113" description="Offset of the paddle shaft from the hand&apos;s long axis towards the palm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="paddle.mass" valueReference="1114" description="Paddle mass, split evenly between the half-paddles (uniform rods)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.8"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="rope.guide.x" valueReference="1115" description="Rope guide (pulley exit) point x in W" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.2"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="rope.guide.halfWidth" valueReference="1116" description="Rope guide |y| in W (right guide at -y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="rope.guide.z" valueReference="1117" description="Rope guide z in W" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.05"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="trolley.mass" valueReference="1118" description="Trolley (seat + footrest) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="trolley.railMin" valueReference="1119" description="Rail travel: lowest trolley position (a warning is logged outside)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="trolley.railMax" valueReference="1120" description="Rail travel: highest trolley position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="task.source" valueReference="1200" description="Task source: 0 Fourier series of eq. 2 (task.*.c1..c5, up to c21 with task.harmonics), 1 External (the seven task inputs), 2 Table (a periodic C2 cubic spline of the cycle phase read from task.file)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="task.strokeRate" valueReference="1201" description="Stroke rate in strokes per minute; one cycle (right + left stroke) lasts 120 / rate seconds" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/min" start="92.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="task.paddle.x.c1" valueReference="1202" description="Fourier coefficient c1 (constant) of task.paddle.x (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="task.paddle.x.c2" valueReference="1203" description="Fourier coefficient c2 (cos(beta)) of task.paddle.x (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="task.paddle.x.c3" valueReference="1204" description="Fourier coefficient c3 (sin(beta)) of task.paddle.x (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="task.paddle.x.c4" valueReference="1205" description="Fourier coefficient c4 (cos(2 beta)) of task.paddle.x (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.06"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="task.paddle.x.c5" valueReference="1206" description="Fourier coefficient c5 (sin(2 beta)) of task.paddle.x (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="task.paddle.y.c1" valueReference="1207" description="Fourier coefficient c1 (constant) of task.paddle.y (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="task.paddle.y.c2" valueReference="1208" description="Fourier coefficient c2 (cos(beta)) of task.paddle.y (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="task.paddle.y.c3" valueReference="1209" description="Fourier coefficient c3 (sin(beta)) of task.paddle.y (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="task.paddle.y.c4" valueReference="1210" description="Fourier coefficient c4 (cos(2 beta)) of task.paddle.y (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="task.paddle.y.c5" valueReference="1211" description="Fourier coefficient c5 (sin(2 beta)) of task.paddle.y (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="task.paddle.z.c1" valueReference="1212" description="Fourier coefficient c1 (constant) of task.paddle.z (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="task.paddle.z.c2" valueReference="1213" description="Fourier coefficient c2 (cos(beta)) of task.paddle.z (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="task.paddle.z.c3" valueReference="1214" description="Fourier coefficient c3 (sin(beta)) of task.paddle.z (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="task.paddle.z.c4" valueReference="1215" description="Fourier coefficient c4 (cos(2 beta)) of task.paddle.z (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.04"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="task.paddle.z.c5" valueReference="1216" description="Fourier coefficient c5 (sin(2 beta)) of task.paddle.z (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="task.paddle.azimuth.c1" valueReference="1217" description="Fourier coefficient c1 (constant) of task.paddle.azimuth (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="task.paddle.azimuth.c2" valueReference="1218" description="Fourier coefficient c2 (cos(beta)) of task.paddle.azimuth (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="task.paddle.azimuth.c3" valueReference="1219" description="Fourier coefficient c3 (sin(beta)) of task.paddle.azimuth (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="task.paddle.azimuth.c4" valueReference="1220" description="Fourier coefficient c4 (cos(2 beta)) of task.paddle.azimuth (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="task.paddle.azimuth.c5" valueReference="1221" description="Fourier coefficient c5 (sin(2 beta)) of task.paddle.azimuth (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="task.paddle.elevation.c1" valueReference="1222" description="Fourier coefficient c1 (constant) of task.paddle.elevation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="task.paddle.elevation.c2" valueReference="1223" description="Fourier coefficient c2 (cos(beta)) of task.paddle.elevation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.2"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="task.paddle.elevation.c3" valueReference="1224" description="Fourier coefficient c3 (sin(beta)) of task.paddle.elevation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.55"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="task.paddle.elevation.c4" valueReference="1225" description="Fourier coefficient c4 (cos(2 beta)) of task.paddle.elevation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="task.paddle.elevation.c5" valueReference="1226" description="Fourier coefficient c5 (sin(2 beta)) of task.paddle.elevation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="task.pelvis.rotation.c1" valueReference="1227" description="Fourier coefficient c1 (constant) of task.pelvis.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="task.pelvis.rotation.c2" valueReference="1228" description="Fourier coefficient c2 (cos(beta)) of task.pelvis.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.17"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="task.pelvis.rotation.c3" valueReference="1229" description="Fourier coefficient c3 (sin(beta)) of task.pelvis.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="task.pelvis.rotation.c4" valueReference="1230" description="Fourier coefficient c4 (cos(2 beta)) of task.pelvis.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="task.pelvis.rotation.c5" valueReference="1231" description="Fourier coefficient c5 (sin(2 beta)) of task.pelvis.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="task.thorax.rotation.c1" valueReference="1232" description="Fourier coefficient c1 (constant) of task.thorax.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="task.thorax.rotation.c2" valueReference="1233" description="Fourier coefficient c2 (cos(beta)) of task.thorax.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.35"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="task.thorax.rotation.c3" valueReference="1234" description="Fourier coefficient c3 (sin(beta)) of task.thorax.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="task.thorax.rotation.c4" valueReference="1235" description="Fourier coefficient c4 (cos(2 beta)) of task.thorax.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="task.thorax.rotation.c5" valueReference="1236" description="Fourier coefficient c5 (sin(2 beta)) of task.thorax.rotation (eq. 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="task.harmonics" valueReference="1237" description="Number N of harmonics of the Fourier task series (task.source = 0): x = c1 + sum over k = 1..N of c(2k) cos(k beta) + c(2k+1) sin(k beta); 2 is eq. 2 (c1..c5), up to 10 (c1..c21); coefficients above c(2N+1) are ignored" causality="parameter" variability="tunable" initial="exact">
      <Integer min="0" max="10" start="2"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="task.file" valueReference="1238" description="Task table of task.source = 2 (Table): a path, resolved against the FMU&apos;s resources directory when relative (the FMU ships sample-tasks.csv there). Text file: &apos;#&apos; comment lines, a header &apos;phase&apos; + the seven task input names, rows of the phase u in [0, 1] (fraction of a cycle, strictly increasing from 0 to 1, the last row repeating the first) and the seven values (m, rad); the FMU uses the periodic cubic spline through the rows (C2), at u = frac(beta / 2 pi) with the cycle phase of task.strokeRate. Read and checked at initialisation; errors name the file and the line" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="ik.damping" valueReference="1300" description="Damping lambda of the upper-limb damped pseudo-inverse" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="ik.tolerance" valueReference="1301" description="Inverse-kinematics convergence tolerance on the task residual and projected gradient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1e-12"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="ik.maxIterations" valueReference="1302" description="Maximum iterations per inverse-kinematics solve" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="60"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="ik.jumpThreshold" valueReference="1303" description="A converged joint step beyond this, relative to the warm-start prediction, counts as a branch jump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.15"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="joint.pelvisRotation.min" valueReference="1304" description="Lower limit of the pelvisRotation joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6108652381980153"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="joint.pelvisRotation.max" valueReference="1305" description="Upper limit of the pelvisRotation joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="joint.hipFlexionRight.min" valueReference="1306" description="Lower limit of the hipFlexionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="joint.hipFlexionRight.max" valueReference="1307" description="Upper limit of the hipFlexionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.443460952792061"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="joint.hipAbductionRight.min" valueReference="1308" description="Lower limit of the hipAbductionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.3490658503988659"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="joint.hipAbductionRight.max" valueReference="1309" description="Upper limit of the hipAbductionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="joint.kneeFlexionRight.min" valueReference="1310" description="Lower limit of the kneeFlexionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="joint.kneeFlexionRight.max" valueReference="1311" description="Upper limit of the kneeFlexionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="joint.hipFlexionLeft.min" valueReference="1312" description="Lower limit of the hipFlexionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="joint.hipFlexionLeft.max" valueReference="1313" description="Upper limit of the hipFlexionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.443460952792061"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="joint.hipAbductionLeft.min" valueReference="1314" description="Lower limit of the hipAbductionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.3490658503988659"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="joint.hipAbductionLeft.max" valueReference="1315" description="Upper limit of the hipAbductionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="joint.kneeFlexionLeft.min" valueReference="1316" description="Lower limit of the kneeFlexionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="joint.kneeFlexionLeft.max" valueReference="1317" description="Upper limit of the kneeFlexionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="joint.thoraxFlexion.min" valueReference="1318" description="Lower limit of the thoraxFlexion joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.5235987755982988"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="joint.thoraxFlexion.max" valueReference="1319" description="Upper limit of the thoraxFlexion joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="joint.thoraxLateralBending.min" valueReference="1320" description="Lower limit of the thoraxLateralBending joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6108652381980153"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="joint.thoraxLateralBending.max" valueReference="1321" description="Upper limit of the thoraxLateralBending joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="joint.thoraxRotation.min" valueReference="1322" description="Lower limit of the thoraxRotation joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.8726646259971648"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="joint.thoraxRotation.max" valueReference="1323" description="Upper limit of the thoraxRotation joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8726646259971648"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="joint.shoulderFlexionRight.min" valueReference="1324" description="Lower limit of the shoulderFlexionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.8726646259971648"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="joint.shoulderFlexionRight.max" valueReference="1325" description="Upper limit of the shoulderFlexionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="joint.shoulderAbductionRight.min" valueReference="1326" description="Lower limit of the shoulderAbductionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.5235987755982988"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="joint.shoulderAbductionRight.max" valueReference="1327" description="Upper limit of the shoulderAbductionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="joint.shoulderRotationRight.min" valueReference="1328" description="Lower limit of the shoulderRotationRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="joint.shoulderRotationRight.max" valueReference="1329" description="Upper limit of the shoulderRotationRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="joint.elbowFlexionRight.min" valueReference="1330" description="Lower limit of the elbowFlexionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="joint.elbowFlexionRight.max" valueReference="1331" description="Upper limit of the elbowFlexionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="joint.forearmPronationRight.min" valueReference="1332" description="Lower limit of the forearmPronationRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="joint.forearmPronationRight.max" valueReference="1333" description="Upper limit of the forearmPronationRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 115 -->
    <ScalarVariable name="joint.wristFlexionRight.min" valueReference="1334" description="Lower limit of the wristFlexionRight joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.2217304763960306"/>
    </ScalarVariable>
    <!-- Index 116 -->
    <ScalarVariable name="joint.wristFlexionRight.max" valueReference="1335" description="Upper limit of the wristFlexionRight joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- Index 117 -->
    <ScalarVariable name="joint.shoulderFlexionLeft.min" valueReference="1336" description="Lower limit of the shoulderFlexionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.8726646259971648"/>
    </ScalarVariable>
    <!-- Index 118 -->
    <ScalarVariable name="joint.shoulderFlexionLeft.max" valueReference="1337" description="Upper limit of the shoulderFlexionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- Index 119 -->
    <ScalarVariable name="joint.shoulderAbductionLeft.min" valueReference="1338" description="Lower limit of the shoulderAbductionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.5235987755982988"/>
    </ScalarVariable>
    <!-- Index 120 -->
    <ScalarVariable name="joint.shoulderAbductionLeft.max" valueReference="1339" description="Upper limit of the shoulderAbductionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- Index 121 -->
    <ScalarVariable name="joint.shoulderRotationLeft.min" valueReference="1340" description="Lower limit of the shoulderRotationLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 122 -->
    <ScalarVariable name="joint.shoulderRotationLeft.max" valueReference="1341" description="Upper limit of the shoulderRotationLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 123 -->
    <ScalarVariable name="joint.elbowFlexionLeft.min" valueReference="1342" description="Lower limit of the elbowFlexionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 124 -->
    <ScalarVariable name="joint.elbowFlexionLeft.max" valueReference="1343" description="Upper limit of the elbowFlexionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- Index 125 -->
    <ScalarVariable name="joint.forearmPronationLeft.min" valueReference="1344" description="Lower limit of the forearmPronationLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 126 -->
    <ScalarVariable name="joint.forearmPronationLeft.max" valueReference="1345" description="Upper limit of the forearmPronationLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 127 -->
    <ScalarVariable name="joint.wristFlexionLeft.min" valueReference="1346" description="Lower limit of the wristFlexionLeft joint range (null-space criterion H)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.2217304763960306"/>
    </ScalarVariable>
    <!-- Index 128 -->
    <ScalarVariable name="joint.wristFlexionLeft.max" valueReference="1347" description="Upper limit of the wristFlexionLeft joint range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- Index 129 -->
    <ScalarVariable name="ik.weight.thoraxFlexion" valueReference="1348" description="Weight w of the thoraxFlexion term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 130 -->
    <ScalarVariable name="ik.weight.thoraxLateralBending" valueReference="1349" description="Weight w of the thoraxLateralBending term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="6.0"/>
    </ScalarVariable>
    <!-- Index 131 -->
    <ScalarVariable name="ik.weight.shoulderFlexionRight" valueReference="1350" description="Weight w of the shoulderFlexionRight term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 132 -->
    <ScalarVariable name="ik.weight.shoulderAbductionRight" valueReference="1351" description="Weight w of the shoulderAbductionRight term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 133 -->
    <ScalarVariable name="ik.weight.shoulderRotationRight" valueReference="1352" description="Weight w of the shoulderRotationRight term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.0"/>
    </ScalarVariable>
    <!-- Index 134 -->
    <ScalarVariable name="ik.weight.elbowFlexionRight" valueReference="1353" description="Weight w of the elbowFlexionRight term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 135 -->
    <ScalarVariable name="ik.weight.forearmPronationRight" valueReference="1354" description="Weight w of the forearmPronationRight term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 136 -->
    <ScalarVariable name="ik.weight.wristFlexionRight" valueReference="1355" description="Weight w of the wristFlexionRight term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 137 -->
    <ScalarVariable name="ik.weight.shoulderFlexionLeft" valueReference="1356" description="Weight w of the shoulderFlexionLeft term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 138 -->
    <ScalarVariable name="ik.weight.shoulderAbductionLeft" valueReference="1357" description="Weight w of the shoulderAbductionLeft term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 139 -->
    <ScalarVariable name="ik.weight.shoulderRotationLeft" valueReference="1358" description="Weight w of the shoulderRotationLeft term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.0"/>
    </ScalarVariable>
    <!-- Index 140 -->
    <ScalarVariable name="ik.weight.elbowFlexionLeft" valueReference="1359" description="Weight w of the elbowFlexionLeft term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 141 -->
    <ScalarVariable name="ik.weight.forearmPronationLeft" valueReference="1360" description="Weight w of the forearmPronationLeft term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 142 -->
    <ScalarVariable name="ik.weight.wristFlexionLeft" valueReference="1361" description="Weight w of the wristFlexionLeft term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 143 -->
    <ScalarVariable name="ik.term.rangeBarrier" valueReference="1362" description="Weight kappa of the range barrier term kappa sum ((q - mid-range) / half-range)^8 of the criterion H, over the 14 free upper-body joints (0: off, the paper&apos;s criterion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2"/>
    </ScalarVariable>
    <!-- Index 144 -->
    <ScalarVariable name="ik.resolution" valueReference="1363" description="How the upper body&apos;s redundancy is resolved: 0 pointwise (the stationary point of the criterion H on the task manifold at each instant, the paper&apos;s eq. 3 approach), 1 over the whole cycle (sum of H over the cycle plus a smoothing term, periodic, joint ranges as hard bounds, solved at initialisation from the default technique by a homotopy; on failure the pointwise criterion, logged). Fourier and Table tasks follow their own whole-cycle solution; External tasks follow that of the parameter tasks (task.*, task.strokeRate: the reference technique), as the pose closest to it on the inputs&apos; task manifold" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- Index 145 -->
    <ScalarVariable name="ik.wholeCycle.smoothing" valueReference="1364" description="Weight mu of the whole-cycle smoothing term mu sum ||D Q&apos;&apos;(phase)||^2 (Q&apos;&apos; the joint accelerations per rad^2 of cycle phase, D = diag(1/range)) against the criterion H (ik.resolution = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 146 -->
    <ScalarVariable name="ik.wholeCycle.boundBarrier" valueReference="1365" description="Weight tau of the whole-cycle hard range barrier tau sum -ln(1 - x^2), x the joint&apos;s place in its range from -1 to 1: the joint ranges are hard bounds of the whole-cycle problem (0: off)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <!-- Index 147 -->
    <ScalarVariable name="ik.wholeCycle.criterion" valueReference="1366" description="Criterion of the whole-cycle problem: 0 the range criterion H plus the smoothing term (the default), 1 minimum phase acceleration (the smoothing term with mu &gt;= 1, H weighted 0.01)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 148 -->
    <ScalarVariable name="task.followAthlete" valueReference="1367" description="Fourier and Table tasks are the reference athlete&apos;s (1.80 m, male) and follow this athlete: the cycle&apos;s mean paddle position in T is scaled by the ratio of the arm lengths (upper arm + forearm + hand); amplitudes and angles unchanged (false: the tasks in absolute metres, the paper&apos;s; set it false for tasks measured on the athlete)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 149 -->
    <ScalarVariable name="ik.externalReference" valueReference="1368" description="External tasks (task.source = 1) with ik.resolution = 1: the technique whose whole-cycle solution the motion follows, as the pose closest to it on the inputs&apos; task manifold: 0 the parameters&apos; (task.*, task.strokeRate), 1 the cycle the inputs paddle, learned from them cycle by cycle (period from the signals, Fourier tasks of the last period, resolved over the whole cycle, blended in over one period; the parameters&apos; technique until a cycle is known and while the inputs do not repeat)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 150 -->
    <ScalarVariable name="bungee.a1" valueReference="1400" description="Bungee force eq. 4, linear coefficient a1 (force on the trolley for q26 &gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="-300.0"/>
    </ScalarVariable>
    <!-- Index 151 -->
    <ScalarVariable name="bungee.a2" valueReference="1401" description="Bungee force eq. 4, quadratic coefficient a2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m2" start="0.0"/>
    </ScalarVariable>
    <!-- Index 152 -->
    <ScalarVariable name="bungee.a3" valueReference="1402" description="Bungee force eq. 4, cubic coefficient a3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m3" start="-50.0"/>
    </ScalarVariable>
    <!-- Index 153 -->
    <ScalarVariable name="friction.coulomb" valueReference="1403" description="Coulomb rail friction F_c, regularised over friction.speed; default measured, about 20 N (Begon, Colloud &amp; Lacouture 2009; 0: the paper&apos;s frictionless rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="20.0"/>
    </ScalarVariable>
    <!-- Index 154 -->
    <ScalarVariable name="friction.viscous" valueReference="1404" description="Viscous rail friction c; default estimated, 0 (none was measured)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 155 -->
    <ScalarVariable name="friction.speed" valueReference="1405" description="Coulomb friction regularisation speed v_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.01"/>
    </ScalarVariable>
    <!-- Index 156 -->
    <ScalarVariable name="cord.k1" valueReference="1406" description="Return-cord torque eq. 8, first Gaussian amplitude k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.6"/>
    </ScalarVariable>
    <!-- Index 157 -->
    <ScalarVariable name="cord.n1" valueReference="1407" description="Return-cord torque, first Gaussian centre n1 [turns]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rev" start="6.0"/>
    </ScalarVariable>
    <!-- Index 158 -->
    <ScalarVariable name="cord.w1" valueReference="1408" description="Return-cord torque, first Gaussian width w1 [turns]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rev" start="4.0"/>
    </ScalarVariable>
    <!-- Index 159 -->
    <ScalarVariable name="cord.k2" valueReference="1409" description="Return-cord torque, second Gaussian amplitude k2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.4"/>
    </ScalarVariable>
    <!-- Index 160 -->
    <ScalarVariable name="cord.n2" valueReference="1410" description="Return-cord torque, second Gaussian centre n2 [turns]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rev" start="12.0"/>
    </ScalarVariable>
    <!-- Index 161 -->
    <ScalarVariable name="cord.w2" valueReference="1411" description="Return-cord torque, second Gaussian width w2 [turns]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rev" start="6.0"/>
    </ScalarVariable>
    <!-- Index 162 -->
    <ScalarVariable name="cord.initialTurns" valueReference="1412" description="Cord turns on each pulley at the start, whatever its rope&apos;s length (cord.reference = 0, the paper&apos;s) [turns]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rev" start="2.0"/>
    </ScalarVariable>
    <!-- Index 163 -->
    <ScalarVariable name="brake.p0" valueReference="1413" description="Air-brake torque eq. 9, constant term p0 (negative: resisting)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="-0.05"/>
    </ScalarVariable>
    <!-- Index 164 -->
    <ScalarVariable name="brake.p1" valueReference="1414" description="Air-brake torque eq. 9, linear term p1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s" start="-0.001"/>
    </ScalarVariable>
    <!-- Index 165 -->
    <ScalarVariable name="brake.p2" valueReference="1415" description="Air-brake torque eq. 9, quadratic term p2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s2" start="-0.002"/>
    </ScalarVariable>
    <!-- Index 166 -->
    <ScalarVariable name="brake.shaft.inertia" valueReference="1416" description="Flywheel + fan inertia about the shaft I29" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.015"/>
    </ScalarVariable>
    <!-- Index 167 -->
    <ScalarVariable name="brake.pulley.inertia" valueReference="1417" description="Inertia of each rope pulley I30 = I31" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0002"/>
    </ScalarVariable>
    <!-- Index 168 -->
    <ScalarVariable name="brake.pulleyRadius" valueReference="1418" description="Radius of each rope pulley R30 = R31" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.035"/>
    </ScalarVariable>
    <!-- Index 169 -->
    <ScalarVariable name="rope.model" valueReference="1419" description="Rope model: 0 rigid (inextensible, the paper&apos;s), 1 compliant (each rope a damped linear spring between its tip and its pulley, tension max(0, k s + c ds/dt), the pulleys as states, taut/slack switches located as events)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 170 -->
    <ScalarVariable name="rope.stiffness" valueReference="1420" description="Stiffness k of each compliant rope (rope.model = 1); default estimated for a 3 m cord of 4 mm braid, EA about 6e4 N" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="20000.0"/>
    </ScalarVariable>
    <!-- Index 171 -->
    <ScalarVariable name="rope.damping" valueReference="1421" description="Damping c of each compliant rope (rope.model = 1); default estimated: the catch (shaft and pulley inertia seen through the rope, 12.4 kg, on the default stiffness) critically damped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1000.0"/>
    </ScalarVariable>
    <!-- Index 172 -->
    <ScalarVariable name="cord.reference" valueReference="1422" description="Where the return cords&apos; turns are counted from: 0 the start, cord.initialTurns on both pulleys whatever the ropes&apos; lengths (the paper&apos;s); 1 the rope&apos;s rest length, cord.restTurns at rope.restLength on both sides, N = N_rest + (l - l_rest) / (2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- Index 173 -->
    <ScalarVariable name="cord.restTurns" valueReference="1423" description="Cord turns on each pulley with its rope at rope.restLength, fully wound (cord.reference = 1); default estimated, the paper&apos;s 2 turns of preload [turns]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rev" start="2.0"/>
    </ScalarVariable>
    <!-- Index 174 -->
    <ScalarVariable name="rope.restLength" valueReference="1424" description="Guide-to-tip length of each rope at rest, fully wound on its pulley (cord.reference = 1); default estimated, 3 cm inside the default run&apos;s shortest rope (0.98 m at the catch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.95"/>
    </ScalarVariable>
    <!-- Index 175 -->
    <ScalarVariable name="initial.trolley.position" valueReference="1500" description="Trolley position q26 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <!-- Index 176 -->
    <ScalarVariable name="initial.trolley.velocity" valueReference="1501" description="Trolley velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 177 -->
    <ScalarVariable name="initial.shaft.angle" valueReference="1502" description="Shaft angle q29 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 178 -->
    <ScalarVariable name="initial.shaft.speed" valueReference="1503" description="Requested shaft speed at the start (raised to the fastest paying-out pulley)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 179 -->
    <ScalarVariable name="solver.tolerance" valueReference="1600" description="Local error tolerance of the embedded Runge-Kutta method (set by fmi2SetupExperiment when toleranceDefined)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <!-- Index 180 -->
    <ScalarVariable name="solver.eventTolerance" valueReference="1601" description="Time tolerance of the mode-switch event location" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e-12"/>
    </ScalarVariable>
    <!-- Index 181 -->
    <ScalarVariable name="solver.maxStep" valueReference="1602" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- Index 182 -->
    <ScalarVariable name="solver.kinematicsStep" valueReference="1603" description="Largest distance between two exact kinematic nodes inside a communication step (the prescribed motion is interpolated between them)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002"/>
    </ScalarVariable>
    <!-- Index 183 -->
    <ScalarVariable name="solver.motionCache" valueReference="1604" description="Fourier tasks: solve the inverse kinematics once per cycle at 8192 phase nodes and interpolate (quintic Hermite) instead of solving at every kinematic node (false: solve at every node)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 184 -->
    <ScalarVariable name="contact.seat.weight.x" valueReference="1700" description="Weight of the seat force x component in the weighted pseudo-inverse (eq. 19)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100.0"/>
    </ScalarVariable>
    <!-- Index 185 -->
    <ScalarVariable name="contact.seat.weight.y" valueReference="1701" description="Weight of the seat force y component in the weighted pseudo-inverse (eq. 19)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100.0"/>
    </ScalarVariable>
    <!-- Index 186 -->
    <ScalarVariable name="contact.seat.weight.z" valueReference="1702" description="Weight of the seat force z component in the weighted pseudo-inverse (eq. 19)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 187 -->
    <ScalarVariable name="contact.foot.weight.x" valueReference="1703" description="Weight of each foot force x component in the weighted pseudo-inverse (eq. 19)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 188 -->
    <ScalarVariable name="contact.foot.weight.y" valueReference="1704" description="Weight of each foot force y component in the weighted pseudo-inverse (eq. 19)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 189 -->
    <ScalarVariable name="contact.foot.weight.z" valueReference="1705" description="Weight of each foot force z component in the weighted pseudo-inverse (eq. 19)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 190 -->
    <ScalarVariable name="contact.model" valueReference="1706" description="Contact-force distribution: 0 the paper&apos;s weighted pseudo-inverse (eq. 19), 1 constrained (seat roll moment, seat yaw friction, unilateral seat, friction pyramids, foot strap, exact root equations)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- Index 191 -->
    <ScalarVariable name="contact.seat.weight.momentX" valueReference="1707" description="Weight of the seat&apos;s roll (x) moment in the constrained distribution (contact.model = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- Index 192 -->
    <ScalarVariable name="contact.seat.friction" valueReference="1708" description="Seat friction coefficient mu_seat (constrained model: |F_x|, |F_y| &lt;= mu F_z; yaw friction torque M_z = -mu r_seat F_z tanh(q1 rate / yawSpeed))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <!-- Index 193 -->
    <ScalarVariable name="contact.seat.yawRadius" valueReference="1709" description="Effective radius r_seat of the seat&apos;s yaw friction torque (constrained model; 0: no yaw moment)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- Index 194 -->
    <ScalarVariable name="contact.seat.yawSpeed" valueReference="1710" description="Regularisation speed of the seat&apos;s yaw friction torque (constrained model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.05"/>
    </ScalarVariable>
    <!-- Index 195 -->
    <ScalarVariable name="contact.seat.rollArm" valueReference="1711" description="Lateral reach d of the seat&apos;s centre of pressure: |M_x| &lt;= d F_z (constrained model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- Index 196 -->
    <ScalarVariable name="contact.foot.friction" valueReference="1712" description="Footrest friction coefficient mu_foot (constrained model)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8"/>
    </ScalarVariable>
    <!-- Index 197 -->
    <ScalarVariable name="contact.foot.strapForce" valueReference="1713" description="Largest pull F_strap of each foot on its strap along the footrest normal (constrained model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="300.0"/>
    </ScalarVariable>
    <!-- Index 198 -->
    <ScalarVariable name="contact.footrest.angle" valueReference="1714" description="Inclination alpha of the footrest plate from the vertical; its normal on the foot is (-cos alpha, 0, sin alpha) (constrained model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <!-- Index 199 -->
    <ScalarVariable name="paddle.junction" valueReference="1715" description="Half-paddle junction: 0 the loop cut at the paddle middle, no force between the halves (the paper&apos;s); 1 a rigid paddle, the halves exchanging the wrench at the middle that minimises the sum of the squared arm joint torques (force.paddleJunction, moment.paddleJunction)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- Index 200 -->
    <ScalarVariable name="task.paddle.x.c6" valueReference="4000" description="Fourier coefficient c6 (cos(3 beta)) of task.paddle.x; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 201 -->
    <ScalarVariable name="task.paddle.x.c7" valueReference="4001" description="Fourier coefficient c7 (sin(3 beta)) of task.paddle.x; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 202 -->
    <ScalarVariable name="task.paddle.x.c8" valueReference="4002" description="Fourier coefficient c8 (cos(4 beta)) of task.paddle.x; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 203 -->
    <ScalarVariable name="task.paddle.x.c9" valueReference="4003" description="Fourier coefficient c9 (sin(4 beta)) of task.paddle.x; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 204 -->
    <ScalarVariable name="task.paddle.x.c10" valueReference="4004" description="Fourier coefficient c10 (cos(5 beta)) of task.paddle.x; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 205 -->
    <ScalarVariable name="task.paddle.x.c11" valueReference="4005" description="Fourier coefficient c11 (sin(5 beta)) of task.paddle.x; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 206 -->
    <ScalarVariable name="task.paddle.x.c12" valueReference="4006" description="Fourier coefficient c12 (cos(6 beta)) of task.paddle.x; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 207 -->
    <ScalarVariable name="task.paddle.x.c13" valueReference="4007" description="Fourier coefficient c13 (sin(6 beta)) of task.paddle.x; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 208 -->
    <ScalarVariable name="task.paddle.x.c14" valueReference="4008" description="Fourier coefficient c14 (cos(7 beta)) of task.paddle.x; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 209 -->
    <ScalarVariable name="task.paddle.x.c15" valueReference="4009" description="Fourier coefficient c15 (sin(7 beta)) of task.paddle.x; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 210 -->
    <ScalarVariable name="task.paddle.x.c16" valueReference="4010" description="Fourier coefficient c16 (cos(8 beta)) of task.paddle.x; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 211 -->
    <ScalarVariable name="task.paddle.x.c17" valueReference="4011" description="Fourier coefficient c17 (sin(8 beta)) of task.paddle.x; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 212 -->
    <ScalarVariable name="task.paddle.x.c18" valueReference="4012" description="Fourier coefficient c18 (cos(9 beta)) of task.paddle.x; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 213 -->
    <ScalarVariable name="task.paddle.x.c19" valueReference="4013" description="Fourier coefficient c19 (sin(9 beta)) of task.paddle.x; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 214 -->
    <ScalarVariable name="task.paddle.x.c20" valueReference="4014" description="Fourier coefficient c20 (cos(10 beta)) of task.paddle.x; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 215 -->
    <ScalarVariable name="task.paddle.x.c21" valueReference="4015" description="Fourier coefficient c21 (sin(10 beta)) of task.paddle.x; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 216 -->
    <ScalarVariable name="task.paddle.y.c6" valueReference="4016" description="Fourier coefficient c6 (cos(3 beta)) of task.paddle.y; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 217 -->
    <ScalarVariable name="task.paddle.y.c7" valueReference="4017" description="Fourier coefficient c7 (sin(3 beta)) of task.paddle.y; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 218 -->
    <ScalarVariable name="task.paddle.y.c8" valueReference="4018" description="Fourier coefficient c8 (cos(4 beta)) of task.paddle.y; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 219 -->
    <ScalarVariable name="task.paddle.y.c9" valueReference="4019" description="Fourier coefficient c9 (sin(4 beta)) of task.paddle.y; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 220 -->
    <ScalarVariable name="task.paddle.y.c10" valueReference="4020" description="Fourier coefficient c10 (cos(5 beta)) of task.paddle.y; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 221 -->
    <ScalarVariable name="task.paddle.y.c11" valueReference="4021" description="Fourier coefficient c11 (sin(5 beta)) of task.paddle.y; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 222 -->
    <ScalarVariable name="task.paddle.y.c12" valueReference="4022" description="Fourier coefficient c12 (cos(6 beta)) of task.paddle.y; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 223 -->
    <ScalarVariable name="task.paddle.y.c13" valueReference="4023" description="Fourier coefficient c13 (sin(6 beta)) of task.paddle.y; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 224 -->
    <ScalarVariable name="task.paddle.y.c14" valueReference="4024" description="Fourier coefficient c14 (cos(7 beta)) of task.paddle.y; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 225 -->
    <ScalarVariable name="task.paddle.y.c15" valueReference="4025" description="Fourier coefficient c15 (sin(7 beta)) of task.paddle.y; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 226 -->
    <ScalarVariable name="task.paddle.y.c16" valueReference="4026" description="Fourier coefficient c16 (cos(8 beta)) of task.paddle.y; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 227 -->
    <ScalarVariable name="task.paddle.y.c17" valueReference="4027" description="Fourier coefficient c17 (sin(8 beta)) of task.paddle.y; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 228 -->
    <ScalarVariable name="task.paddle.y.c18" valueReference="4028" description="Fourier coefficient c18 (cos(9 beta)) of task.paddle.y; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 229 -->
    <ScalarVariable name="task.paddle.y.c19" valueReference="4029" description="Fourier coefficient c19 (sin(9 beta)) of task.paddle.y; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 230 -->
    <ScalarVariable name="task.paddle.y.c20" valueReference="4030" description="Fourier coefficient c20 (cos(10 beta)) of task.paddle.y; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 231 -->
    <ScalarVariable name="task.paddle.y.c21" valueReference="4031" description="Fourier coefficient c21 (sin(10 beta)) of task.paddle.y; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 232 -->
    <ScalarVariable name="task.paddle.z.c6" valueReference="4032" description="Fourier coefficient c6 (cos(3 beta)) of task.paddle.z; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 233 -->
    <ScalarVariable name="task.paddle.z.c7" valueReference="4033" description="Fourier coefficient c7 (sin(3 beta)) of task.paddle.z; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 234 -->
    <ScalarVariable name="task.paddle.z.c8" valueReference="4034" description="Fourier coefficient c8 (cos(4 beta)) of task.paddle.z; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 235 -->
    <ScalarVariable name="task.paddle.z.c9" valueReference="4035" description="Fourier coefficient c9 (sin(4 beta)) of task.paddle.z; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 236 -->
    <ScalarVariable name="task.paddle.z.c10" valueReference="4036" description="Fourier coefficient c10 (cos(5 beta)) of task.paddle.z; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 237 -->
    <ScalarVariable name="task.paddle.z.c11" valueReference="4037" description="Fourier coefficient c11 (sin(5 beta)) of task.paddle.z; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 238 -->
    <ScalarVariable name="task.paddle.z.c12" valueReference="4038" description="Fourier coefficient c12 (cos(6 beta)) of task.paddle.z; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 239 -->
    <ScalarVariable name="task.paddle.z.c13" valueReference="4039" description="Fourier coefficient c13 (sin(6 beta)) of task.paddle.z; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 240 -->
    <ScalarVariable name="task.paddle.z.c14" valueReference="4040" description="Fourier coefficient c14 (cos(7 beta)) of task.paddle.z; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 241 -->
    <ScalarVariable name="task.paddle.z.c15" valueReference="4041" description="Fourier coefficient c15 (sin(7 beta)) of task.paddle.z; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 242 -->
    <ScalarVariable name="task.paddle.z.c16" valueReference="4042" description="Fourier coefficient c16 (cos(8 beta)) of task.paddle.z; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 243 -->
    <ScalarVariable name="task.paddle.z.c17" valueReference="4043" description="Fourier coefficient c17 (sin(8 beta)) of task.paddle.z; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 244 -->
    <ScalarVariable name="task.paddle.z.c18" valueReference="4044" description="Fourier coefficient c18 (cos(9 beta)) of task.paddle.z; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 245 -->
    <ScalarVariable name="task.paddle.z.c19" valueReference="4045" description="Fourier coefficient c19 (sin(9 beta)) of task.paddle.z; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 246 -->
    <ScalarVariable name="task.paddle.z.c20" valueReference="4046" description="Fourier coefficient c20 (cos(10 beta)) of task.paddle.z; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 247 -->
    <ScalarVariable name="task.paddle.z.c21" valueReference="4047" description="Fourier coefficient c21 (sin(10 beta)) of task.paddle.z; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 248 -->
    <ScalarVariable name="task.paddle.azimuth.c6" valueReference="4048" description="Fourier coefficient c6 (cos(3 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 249 -->
    <ScalarVariable name="task.paddle.azimuth.c7" valueReference="4049" description="Fourier coefficient c7 (sin(3 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 250 -->
    <ScalarVariable name="task.paddle.azimuth.c8" valueReference="4050" description="Fourier coefficient c8 (cos(4 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 251 -->
    <ScalarVariable name="task.paddle.azimuth.c9" valueReference="4051" description="Fourier coefficient c9 (sin(4 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 252 -->
    <ScalarVariable name="task.paddle.azimuth.c10" valueReference="4052" description="Fourier coefficient c10 (cos(5 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 253 -->
    <ScalarVariable name="task.paddle.azimuth.c11" valueReference="4053" description="Fourier coefficient c11 (sin(5 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 254 -->
    <ScalarVariable name="task.paddle.azimuth.c12" valueReference="4054" description="Fourier coefficient c12 (cos(6 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 255 -->
    <ScalarVariable name="task.paddle.azimuth.c13" valueReference="4055" description="Fourier coefficient c13 (sin(6 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 256 -->
    <ScalarVariable name="task.paddle.azimuth.c14" valueReference="4056" description="Fourier coefficient c14 (cos(7 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 257 -->
    <ScalarVariable name="task.paddle.azimuth.c15" valueReference="4057" description="Fourier coefficient c15 (sin(7 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 258 -->
    <ScalarVariable name="task.paddle.azimuth.c16" valueReference="4058" description="Fourier coefficient c16 (cos(8 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 259 -->
    <ScalarVariable name="task.paddle.azimuth.c17" valueReference="4059" description="Fourier coefficient c17 (sin(8 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 260 -->
    <ScalarVariable name="task.paddle.azimuth.c18" valueReference="4060" description="Fourier coefficient c18 (cos(9 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 261 -->
    <ScalarVariable name="task.paddle.azimuth.c19" valueReference="4061" description="Fourier coefficient c19 (sin(9 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 262 -->
    <ScalarVariable name="task.paddle.azimuth.c20" valueReference="4062" description="Fourier coefficient c20 (cos(10 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 263 -->
    <ScalarVariable name="task.paddle.azimuth.c21" valueReference="4063" description="Fourier coefficient c21 (sin(10 beta)) of task.paddle.azimuth; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 264 -->
    <ScalarVariable name="task.paddle.elevation.c6" valueReference="4064" description="Fourier coefficient c6 (cos(3 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 265 -->
    <ScalarVariable name="task.paddle.elevation.c7" valueReference="4065" description="Fourier coefficient c7 (sin(3 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 266 -->
    <ScalarVariable name="task.paddle.elevation.c8" valueReference="4066" description="Fourier coefficient c8 (cos(4 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 267 -->
    <ScalarVariable name="task.paddle.elevation.c9" valueReference="4067" description="Fourier coefficient c9 (sin(4 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 268 -->
    <ScalarVariable name="task.paddle.elevation.c10" valueReference="4068" description="Fourier coefficient c10 (cos(5 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 269 -->
    <ScalarVariable name="task.paddle.elevation.c11" valueReference="4069" description="Fourier coefficient c11 (sin(5 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 270 -->
    <ScalarVariable name="task.paddle.elevation.c12" valueReference="4070" description="Fourier coefficient c12 (cos(6 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 271 -->
    <ScalarVariable name="task.paddle.elevation.c13" valueReference="4071" description="Fourier coefficient c13 (sin(6 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 272 -->
    <ScalarVariable name="task.paddle.elevation.c14" valueReference="4072" description="Fourier coefficient c14 (cos(7 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 273 -->
    <ScalarVariable name="task.paddle.elevation.c15" valueReference="4073" description="Fourier coefficient c15 (sin(7 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 274 -->
    <ScalarVariable name="task.paddle.elevation.c16" valueReference="4074" description="Fourier coefficient c16 (cos(8 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 275 -->
    <ScalarVariable name="task.paddle.elevation.c17" valueReference="4075" description="Fourier coefficient c17 (sin(8 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 276 -->
    <ScalarVariable name="task.paddle.elevation.c18" valueReference="4076" description="Fourier coefficient c18 (cos(9 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 277 -->
    <ScalarVariable name="task.paddle.elevation.c19" valueReference="4077" description="Fourier coefficient c19 (sin(9 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 278 -->
    <ScalarVariable name="task.paddle.elevation.c20" valueReference="4078" description="Fourier coefficient c20 (cos(10 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 279 -->
    <ScalarVariable name="task.paddle.elevation.c21" valueReference="4079" description="Fourier coefficient c21 (sin(10 beta)) of task.paddle.elevation; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 280 -->
    <ScalarVariable name="task.pelvis.rotation.c6" valueReference="4080" description="Fourier coefficient c6 (cos(3 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 281 -->
    <ScalarVariable name="task.pelvis.rotation.c7" valueReference="4081" description="Fourier coefficient c7 (sin(3 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 282 -->
    <ScalarVariable name="task.pelvis.rotation.c8" valueReference="4082" description="Fourier coefficient c8 (cos(4 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 283 -->
    <ScalarVariable name="task.pelvis.rotation.c9" valueReference="4083" description="Fourier coefficient c9 (sin(4 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 284 -->
    <ScalarVariable name="task.pelvis.rotation.c10" valueReference="4084" description="Fourier coefficient c10 (cos(5 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 285 -->
    <ScalarVariable name="task.pelvis.rotation.c11" valueReference="4085" description="Fourier coefficient c11 (sin(5 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 286 -->
    <ScalarVariable name="task.pelvis.rotation.c12" valueReference="4086" description="Fourier coefficient c12 (cos(6 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 287 -->
    <ScalarVariable name="task.pelvis.rotation.c13" valueReference="4087" description="Fourier coefficient c13 (sin(6 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 288 -->
    <ScalarVariable name="task.pelvis.rotation.c14" valueReference="4088" description="Fourier coefficient c14 (cos(7 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 289 -->
    <ScalarVariable name="task.pelvis.rotation.c15" valueReference="4089" description="Fourier coefficient c15 (sin(7 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 290 -->
    <ScalarVariable name="task.pelvis.rotation.c16" valueReference="4090" description="Fourier coefficient c16 (cos(8 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 291 -->
    <ScalarVariable name="task.pelvis.rotation.c17" valueReference="4091" description="Fourier coefficient c17 (sin(8 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 292 -->
    <ScalarVariable name="task.pelvis.rotation.c18" valueReference="4092" description="Fourier coefficient c18 (cos(9 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 293 -->
    <ScalarVariable name="task.pelvis.rotation.c19" valueReference="4093" description="Fourier coefficient c19 (sin(9 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 294 -->
    <ScalarVariable name="task.pelvis.rotation.c20" valueReference="4094" description="Fourier coefficient c20 (cos(10 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 295 -->
    <ScalarVariable name="task.pelvis.rotation.c21" valueReference="4095" description="Fourier coefficient c21 (sin(10 beta)) of task.pelvis.rotation; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 296 -->
    <ScalarVariable name="task.thorax.rotation.c6" valueReference="4096" description="Fourier coefficient c6 (cos(3 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 297 -->
    <ScalarVariable name="task.thorax.rotation.c7" valueReference="4097" description="Fourier coefficient c7 (sin(3 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 298 -->
    <ScalarVariable name="task.thorax.rotation.c8" valueReference="4098" description="Fourier coefficient c8 (cos(4 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 299 -->
    <ScalarVariable name="task.thorax.rotation.c9" valueReference="4099" description="Fourier coefficient c9 (sin(4 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 300 -->
    <ScalarVariable name="task.thorax.rotation.c10" valueReference="4100" description="Fourier coefficient c10 (cos(5 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 301 -->
    <ScalarVariable name="task.thorax.rotation.c11" valueReference="4101" description="Fourier coefficient c11 (sin(5 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 302 -->
    <ScalarVariable name="task.thorax.rotation.c12" valueReference="4102" description="Fourier coefficient c12 (cos(6 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 303 -->
    <ScalarVariable name="task.thorax.rotation.c13" valueReference="4103" description="Fourier coefficient c13 (sin(6 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 304 -->
    <ScalarVariable name="task.thorax.rotation.c14" valueReference="4104" description="Fourier coefficient c14 (cos(7 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 305 -->
    <ScalarVariable name="task.thorax.rotation.c15" valueReference="4105" description="Fourier coefficient c15 (sin(7 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 306 -->
    <ScalarVariable name="task.thorax.rotation.c16" valueReference="4106" description="Fourier coefficient c16 (cos(8 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 307 -->
    <ScalarVariable name="task.thorax.rotation.c17" valueReference="4107" description="Fourier coefficient c17 (sin(8 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 308 -->
    <ScalarVariable name="task.thorax.rotation.c18" valueReference="4108" description="Fourier coefficient c18 (cos(9 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 309 -->
    <ScalarVariable name="task.thorax.rotation.c19" valueReference="4109" description="Fourier coefficient c19 (sin(9 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 310 -->
    <ScalarVariable name="task.thorax.rotation.c20" valueReference="4110" description="Fourier coefficient c20 (cos(10 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 311 -->
    <ScalarVariable name="task.thorax.rotation.c21" valueReference="4111" description="Fourier coefficient c21 (sin(10 beta)) of task.thorax.rotation; used when task.harmonics &gt;= 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 312 -->
    <ScalarVariable name="trolley.position" valueReference="5000" description="Trolley position q26 (0: bungee unstretched)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 313 -->
    <ScalarVariable name="trolley.velocity" valueReference="5001" description="Trolley velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="312"/>
    </ScalarVariable>
    <!-- Index 314 -->
    <ScalarVariable name="trolley.acceleration" valueReference="5002" description="Trolley acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="313"/>
    </ScalarVariable>
    <!-- Index 315 -->
    <ScalarVariable name="brake.shaft.angle" valueReference="5003" description="Air-brake shaft angle q29" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 316 -->
    <ScalarVariable name="brake.shaft.speed" valueReference="5004" description="Air-brake shaft speed omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="315"/>
    </ScalarVariable>
    <!-- Index 317 -->
    <ScalarVariable name="brake.pulleyRight.angle" valueReference="5005" description="Right rope pulley angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 318 -->
    <ScalarVariable name="brake.pulleyRight.speed" valueReference="5006" description="Right rope pulley speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 319 -->
    <ScalarVariable name="brake.pulleyLeft.angle" valueReference="5007" description="Left rope pulley angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 320 -->
    <ScalarVariable name="brake.pulleyLeft.speed" valueReference="5008" description="Left rope pulley speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 321 -->
    <ScalarVariable name="brake.mode" valueReference="5009" description="Freewheel mode: 0 free, 1 right pulley drives, 2 left pulley drives, 3 shaft stopped" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 322 -->
    <ScalarVariable name="brake.eventCount" valueReference="5010" description="Number of air-brake mode switches since the start" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 323 -->
    <ScalarVariable name="brake.shaft.acceleration" valueReference="5011" description="Air-brake shaft acceleration (tau29/I29 free, the driving pulley&apos;s acceleration when one drives, 0 stopped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="316"/>
    </ScalarVariable>
    <!-- Index 324 -->
    <ScalarVariable name="cord.turnsRight" valueReference="5012" description="Return-cord turns on the right pulley, N = phi / (2 pi): the cord&apos;s torque follows them (counted from the rope&apos;s rest length, or from the start with cord.reference = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rev"/>
    </ScalarVariable>
    <!-- Index 325 -->
    <ScalarVariable name="cord.turnsLeft" valueReference="5013" description="Return-cord turns on the left pulley, N = phi / (2 pi): the cord&apos;s torque follows them (counted from the rope&apos;s rest length, or from the start with cord.reference = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rev"/>
    </ScalarVariable>
    <!-- Index 326 -->
    <ScalarVariable name="force.bungee" valueReference="5100" description="Bungee force on the trolley, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 327 -->
    <ScalarVariable name="force.friction" valueReference="5101" description="Rail friction force on the trolley, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 328 -->
    <ScalarVariable name="force.ropeRight.tension" valueReference="5102" description="Right rope tension (negative: the taut-rope assumption fails)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 329 -->
    <ScalarVariable name="force.ropeLeft.tension" valueReference="5103" description="Left rope tension (negative: the taut-rope assumption fails)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 330 -->
    <ScalarVariable name="force.tipRight.x" valueReference="5104" description="Rope force on the right paddle tip, x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 331 -->
    <ScalarVariable name="force.tipRight.y" valueReference="5105" description="Rope force on the right paddle tip, y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 332 -->
    <ScalarVariable name="force.tipRight.z" valueReference="5106" description="Rope force on the right paddle tip, z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 333 -->
    <ScalarVariable name="force.tipLeft.x" valueReference="5107" description="Rope force on the left paddle tip, x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 334 -->
    <ScalarVariable name="force.tipLeft.y" valueReference="5108" description="Rope force on the left paddle tip, y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 335 -->
    <ScalarVariable name="force.tipLeft.z" valueReference="5109" description="Rope force on the left paddle tip, z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 336 -->
    <ScalarVariable name="force.seat.x" valueReference="5110" description="Seat force on the pelvis at the seat point S, x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 337 -->
    <ScalarVariable name="force.seat.y" valueReference="5111" description="Seat force on the pelvis at the seat point S, y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 338 -->
    <ScalarVariable name="force.seat.z" valueReference="5112" description="Seat force on the pelvis at the seat point S, z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 339 -->
    <ScalarVariable name="force.footRight.x" valueReference="5113" description="Footrest force on the right foot at the ankle joint centre, x in W (depends on the contact model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 340 -->
    <ScalarVariable name="force.footRight.y" valueReference="5114" description="Footrest force on the right foot at the ankle joint centre, y in W (depends on the contact model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 341 -->
    <ScalarVariable name="force.footRight.z" valueReference="5115" description="Footrest force on the right foot at the ankle joint centre, z in W (depends on the contact model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 342 -->
    <ScalarVariable name="force.footLeft.x" valueReference="5116" description="Footrest force on the left foot at the ankle joint centre, x in W (depends on the contact model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 343 -->
    <ScalarVariable name="force.footLeft.y" valueReference="5117" description="Footrest force on the left foot at the ankle joint centre, y in W (depends on the contact model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 344 -->
    <ScalarVariable name="force.footLeft.z" valueReference="5118" description="Footrest force on the left foot at the ankle joint centre, z in W (depends on the contact model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 345 -->
    <ScalarVariable name="rope.stretchRight" valueReference="5119" description="Stretch of the right compliant rope, s = l - l0 - R (phi - phi0) (0 with rigid ropes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 346 -->
    <ScalarVariable name="rope.stretchLeft" valueReference="5120" description="Stretch of the left compliant rope, s = l - l0 - R (phi - phi0) (0 with rigid ropes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 347 -->
    <ScalarVariable name="force.paddleJunction.x" valueReference="5121" description="Force of the left half-paddle on the right one at the paddle middle, x in W (paddle.junction = 1; 0 when the loop is cut)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 348 -->
    <ScalarVariable name="force.paddleJunction.y" valueReference="5122" description="Force of the left half-paddle on the right one at the paddle middle, y in W (paddle.junction = 1; 0 when the loop is cut)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 349 -->
    <ScalarVariable name="force.paddleJunction.z" valueReference="5123" description="Force of the left half-paddle on the right one at the paddle middle, z in W (paddle.junction = 1; 0 when the loop is cut)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 350 -->
    <ScalarVariable name="moment.paddleJunction.x" valueReference="5124" description="Moment of the left half-paddle on the right one about the paddle middle, x in W (paddle.junction = 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 351 -->
    <ScalarVariable name="moment.paddleJunction.y" valueReference="5125" description="Moment of the left half-paddle on the right one about the paddle middle, y in W (paddle.junction = 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 352 -->
    <ScalarVariable name="moment.paddleJunction.z" valueReference="5126" description="Moment of the left half-paddle on the right one about the paddle middle, z in W (paddle.junction = 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 353 -->
    <ScalarVariable name="tip.right.x" valueReference="5200" description="Right paddle-tip position, x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 354 -->
    <ScalarVariable name="tip.right.y" valueReference="5201" description="Right paddle-tip position, y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 355 -->
    <ScalarVariable name="tip.right.z" valueReference="5202" description="Right paddle-tip position, z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 356 -->
    <ScalarVariable name="tip.left.x" valueReference="5203" description="Left paddle-tip position, x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 357 -->
    <ScalarVariable name="tip.left.y" valueReference="5204" description="Left paddle-tip position, y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 358 -->
    <ScalarVariable name="tip.left.z" valueReference="5205" description="Left paddle-tip position, z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 359 -->
    <ScalarVariable name="athlete.com.x" valueReference="5206" description="Centre of mass of the paddler and paddle, x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 360 -->
    <ScalarVariable name="athlete.com.y" valueReference="5207" description="Centre of mass of the paddler and paddle, y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 361 -->
    <ScalarVariable name="athlete.com.z" valueReference="5208" description="Centre of mass of the paddler and paddle, z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 362 -->
    <ScalarVariable name="point.seat.x" valueReference="5300" description="Landmark seat (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 363 -->
    <ScalarVariable name="point.seat.y" valueReference="5301" description="Landmark seat (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 364 -->
    <ScalarVariable name="point.seat.z" valueReference="5302" description="Landmark seat (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 365 -->
    <ScalarVariable name="point.hipRight.x" valueReference="5303" description="Landmark hipRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 366 -->
    <ScalarVariable name="point.hipRight.y" valueReference="5304" description="Landmark hipRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 367 -->
    <ScalarVariable name="point.hipRight.z" valueReference="5305" description="Landmark hipRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 368 -->
    <ScalarVariable name="point.kneeRight.x" valueReference="5306" description="Landmark kneeRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 369 -->
    <ScalarVariable name="point.kneeRight.y" valueReference="5307" description="Landmark kneeRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 370 -->
    <ScalarVariable name="point.kneeRight.z" valueReference="5308" description="Landmark kneeRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 371 -->
    <ScalarVariable name="point.ankleRight.x" valueReference="5309" description="Landmark ankleRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 372 -->
    <ScalarVariable name="point.ankleRight.y" valueReference="5310" description="Landmark ankleRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 373 -->
    <ScalarVariable name="point.ankleRight.z" valueReference="5311" description="Landmark ankleRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 374 -->
    <ScalarVariable name="point.hipLeft.x" valueReference="5312" description="Landmark hipLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 375 -->
    <ScalarVariable name="point.hipLeft.y" valueReference="5313" description="Landmark hipLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 376 -->
    <ScalarVariable name="point.hipLeft.z" valueReference="5314" description="Landmark hipLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 377 -->
    <ScalarVariable name="point.kneeLeft.x" valueReference="5315" description="Landmark kneeLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 378 -->
    <ScalarVariable name="point.kneeLeft.y" valueReference="5316" description="Landmark kneeLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 379 -->
    <ScalarVariable name="point.kneeLeft.z" valueReference="5317" description="Landmark kneeLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 380 -->
    <ScalarVariable name="point.ankleLeft.x" valueReference="5318" description="Landmark ankleLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 381 -->
    <ScalarVariable name="point.ankleLeft.y" valueReference="5319" description="Landmark ankleLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 382 -->
    <ScalarVariable name="point.ankleLeft.z" valueReference="5320" description="Landmark ankleLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 383 -->
    <ScalarVariable name="point.lumbar.x" valueReference="5321" description="Landmark lumbar (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 384 -->
    <ScalarVariable name="point.lumbar.y" valueReference="5322" description="Landmark lumbar (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 385 -->
    <ScalarVariable name="point.lumbar.z" valueReference="5323" description="Landmark lumbar (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 386 -->
    <ScalarVariable name="point.neck.x" valueReference="5324" description="Landmark neck (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 387 -->
    <ScalarVariable name="point.neck.y" valueReference="5325" description="Landmark neck (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 388 -->
    <ScalarVariable name="point.neck.z" valueReference="5326" description="Landmark neck (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 389 -->
    <ScalarVariable name="point.headTop.x" valueReference="5327" description="Landmark headTop (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 390 -->
    <ScalarVariable name="point.headTop.y" valueReference="5328" description="Landmark headTop (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 391 -->
    <ScalarVariable name="point.headTop.z" valueReference="5329" description="Landmark headTop (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 392 -->
    <ScalarVariable name="point.shoulderRight.x" valueReference="5330" description="Landmark shoulderRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 393 -->
    <ScalarVariable name="point.shoulderRight.y" valueReference="5331" description="Landmark shoulderRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 394 -->
    <ScalarVariable name="point.shoulderRight.z" valueReference="5332" description="Landmark shoulderRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 395 -->
    <ScalarVariable name="point.elbowRight.x" valueReference="5333" description="Landmark elbowRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 396 -->
    <ScalarVariable name="point.elbowRight.y" valueReference="5334" description="Landmark elbowRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 397 -->
    <ScalarVariable name="point.elbowRight.z" valueReference="5335" description="Landmark elbowRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 398 -->
    <ScalarVariable name="point.wristRight.x" valueReference="5336" description="Landmark wristRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 399 -->
    <ScalarVariable name="point.wristRight.y" valueReference="5337" description="Landmark wristRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 400 -->
    <ScalarVariable name="point.wristRight.z" valueReference="5338" description="Landmark wristRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 401 -->
    <ScalarVariable name="point.gripRight.x" valueReference="5339" description="Landmark gripRight (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 402 -->
    <ScalarVariable name="point.gripRight.y" valueReference="5340" description="Landmark gripRight (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 403 -->
    <ScalarVariable name="point.gripRight.z" valueReference="5341" description="Landmark gripRight (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 404 -->
    <ScalarVariable name="point.shoulderLeft.x" valueReference="5342" description="Landmark shoulderLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 405 -->
    <ScalarVariable name="point.shoulderLeft.y" valueReference="5343" description="Landmark shoulderLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 406 -->
    <ScalarVariable name="point.shoulderLeft.z" valueReference="5344" description="Landmark shoulderLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 407 -->
    <ScalarVariable name="point.elbowLeft.x" valueReference="5345" description="Landmark elbowLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 408 -->
    <ScalarVariable name="point.elbowLeft.y" valueReference="5346" description="Landmark elbowLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 409 -->
    <ScalarVariable name="point.elbowLeft.z" valueReference="5347" description="Landmark elbowLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 410 -->
    <ScalarVariable name="point.wristLeft.x" valueReference="5348" description="Landmark wristLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 411 -->
    <ScalarVariable name="point.wristLeft.y" valueReference="5349" description="Landmark wristLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 412 -->
    <ScalarVariable name="point.wristLeft.z" valueReference="5350" description="Landmark wristLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 413 -->
    <ScalarVariable name="point.gripLeft.x" valueReference="5351" description="Landmark gripLeft (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 414 -->
    <ScalarVariable name="point.gripLeft.y" valueReference="5352" description="Landmark gripLeft (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 415 -->
    <ScalarVariable name="point.gripLeft.z" valueReference="5353" description="Landmark gripLeft (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 416 -->
    <ScalarVariable name="point.paddleMiddle.x" valueReference="5354" description="Landmark paddleMiddle (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 417 -->
    <ScalarVariable name="point.paddleMiddle.y" valueReference="5355" description="Landmark paddleMiddle (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 418 -->
    <ScalarVariable name="point.paddleMiddle.z" valueReference="5356" description="Landmark paddleMiddle (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 419 -->
    <ScalarVariable name="point.trolley.x" valueReference="5357" description="Landmark trolley (for drawing the paddler), x in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 420 -->
    <ScalarVariable name="point.trolley.y" valueReference="5358" description="Landmark trolley (for drawing the paddler), y in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 421 -->
    <ScalarVariable name="point.trolley.z" valueReference="5359" description="Landmark trolley (for drawing the paddler), z in W" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 422 -->
    <ScalarVariable name="joint.pelvisRotation.angle" valueReference="5400" description="Joint angle q1 (pelvisRotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 423 -->
    <ScalarVariable name="joint.pelvisRotation.velocity" valueReference="5401" description="Joint velocity of q1 (pelvisRotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 424 -->
    <ScalarVariable name="joint.pelvisRotation.acceleration" valueReference="5402" description="Joint acceleration of q1 (pelvisRotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 425 -->
    <ScalarVariable name="joint.hipFlexionRight.angle" valueReference="5403" description="Joint angle q2 (hipFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 426 -->
    <ScalarVariable name="joint.hipFlexionRight.velocity" valueReference="5404" description="Joint velocity of q2 (hipFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 427 -->
    <ScalarVariable name="joint.hipFlexionRight.acceleration" valueReference="5405" description="Joint acceleration of q2 (hipFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 428 -->
    <ScalarVariable name="joint.hipFlexionRight.torque" valueReference="5406" description="Joint torque of q2 (hipFlexionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 429 -->
    <ScalarVariable name="joint.hipAbductionRight.angle" valueReference="5407" description="Joint angle q3 (hipAbductionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 430 -->
    <ScalarVariable name="joint.hipAbductionRight.velocity" valueReference="5408" description="Joint velocity of q3 (hipAbductionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 431 -->
    <ScalarVariable name="joint.hipAbductionRight.acceleration" valueReference="5409" description="Joint acceleration of q3 (hipAbductionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 432 -->
    <ScalarVariable name="joint.hipAbductionRight.torque" valueReference="5410" description="Joint torque of q3 (hipAbductionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 433 -->
    <ScalarVariable name="joint.kneeFlexionRight.angle" valueReference="5411" description="Joint angle q4 (kneeFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 434 -->
    <ScalarVariable name="joint.kneeFlexionRight.velocity" valueReference="5412" description="Joint velocity of q4 (kneeFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 435 -->
    <ScalarVariable name="joint.kneeFlexionRight.acceleration" valueReference="5413" description="Joint acceleration of q4 (kneeFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 436 -->
    <ScalarVariable name="joint.kneeFlexionRight.torque" valueReference="5414" description="Joint torque of q4 (kneeFlexionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 437 -->
    <ScalarVariable name="joint.hipFlexionLeft.angle" valueReference="5415" description="Joint angle q5 (hipFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 438 -->
    <ScalarVariable name="joint.hipFlexionLeft.velocity" valueReference="5416" description="Joint velocity of q5 (hipFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 439 -->
    <ScalarVariable name="joint.hipFlexionLeft.acceleration" valueReference="5417" description="Joint acceleration of q5 (hipFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 440 -->
    <ScalarVariable name="joint.hipFlexionLeft.torque" valueReference="5418" description="Joint torque of q5 (hipFlexionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 441 -->
    <ScalarVariable name="joint.hipAbductionLeft.angle" valueReference="5419" description="Joint angle q6 (hipAbductionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 442 -->
    <ScalarVariable name="joint.hipAbductionLeft.velocity" valueReference="5420" description="Joint velocity of q6 (hipAbductionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 443 -->
    <ScalarVariable name="joint.hipAbductionLeft.acceleration" valueReference="5421" description="Joint acceleration of q6 (hipAbductionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 444 -->
    <ScalarVariable name="joint.hipAbductionLeft.torque" valueReference="5422" description="Joint torque of q6 (hipAbductionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 445 -->
    <ScalarVariable name="joint.kneeFlexionLeft.angle" valueReference="5423" description="Joint angle q7 (kneeFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 446 -->
    <ScalarVariable name="joint.kneeFlexionLeft.velocity" valueReference="5424" description="Joint velocity of q7 (kneeFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 447 -->
    <ScalarVariable name="joint.kneeFlexionLeft.acceleration" valueReference="5425" description="Joint acceleration of q7 (kneeFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 448 -->
    <ScalarVariable name="joint.kneeFlexionLeft.torque" valueReference="5426" description="Joint torque of q7 (kneeFlexionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 449 -->
    <ScalarVariable name="joint.thoraxFlexion.angle" valueReference="5427" description="Joint angle q8 (thoraxFlexion)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 450 -->
    <ScalarVariable name="joint.thoraxFlexion.velocity" valueReference="5428" description="Joint velocity of q8 (thoraxFlexion)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 451 -->
    <ScalarVariable name="joint.thoraxFlexion.acceleration" valueReference="5429" description="Joint acceleration of q8 (thoraxFlexion)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 452 -->
    <ScalarVariable name="joint.thoraxFlexion.torque" valueReference="5430" description="Joint torque of q8 (thoraxFlexion), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 453 -->
    <ScalarVariable name="joint.thoraxLateralBending.angle" valueReference="5431" description="Joint angle q9 (thoraxLateralBending)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 454 -->
    <ScalarVariable name="joint.thoraxLateralBending.velocity" valueReference="5432" description="Joint velocity of q9 (thoraxLateralBending)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 455 -->
    <ScalarVariable name="joint.thoraxLateralBending.acceleration" valueReference="5433" description="Joint acceleration of q9 (thoraxLateralBending)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 456 -->
    <ScalarVariable name="joint.thoraxLateralBending.torque" valueReference="5434" description="Joint torque of q9 (thoraxLateralBending), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 457 -->
    <ScalarVariable name="joint.thoraxRotation.angle" valueReference="5435" description="Joint angle q10 (thoraxRotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 458 -->
    <ScalarVariable name="joint.thoraxRotation.velocity" valueReference="5436" description="Joint velocity of q10 (thoraxRotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 459 -->
    <ScalarVariable name="joint.thoraxRotation.acceleration" valueReference="5437" description="Joint acceleration of q10 (thoraxRotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 460 -->
    <ScalarVariable name="joint.thoraxRotation.torque" valueReference="5438" description="Joint torque of q10 (thoraxRotation), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 461 -->
    <ScalarVariable name="joint.shoulderFlexionRight.angle" valueReference="5439" description="Joint angle q11 (shoulderFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 462 -->
    <ScalarVariable name="joint.shoulderFlexionRight.velocity" valueReference="5440" description="Joint velocity of q11 (shoulderFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 463 -->
    <ScalarVariable name="joint.shoulderFlexionRight.acceleration" valueReference="5441" description="Joint acceleration of q11 (shoulderFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 464 -->
    <ScalarVariable name="joint.shoulderFlexionRight.torque" valueReference="5442" description="Joint torque of q11 (shoulderFlexionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 465 -->
    <ScalarVariable name="joint.shoulderAbductionRight.angle" valueReference="5443" description="Joint angle q12 (shoulderAbductionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 466 -->
    <ScalarVariable name="joint.shoulderAbductionRight.velocity" valueReference="5444" description="Joint velocity of q12 (shoulderAbductionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 467 -->
    <ScalarVariable name="joint.shoulderAbductionRight.acceleration" valueReference="5445" description="Joint acceleration of q12 (shoulderAbductionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 468 -->
    <ScalarVariable name="joint.shoulderAbductionRight.torque" valueReference="5446" description="Joint torque of q12 (shoulderAbductionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 469 -->
    <ScalarVariable name="joint.shoulderRotationRight.angle" valueReference="5447" description="Joint angle q13 (shoulderRotationRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 470 -->
    <ScalarVariable name="joint.shoulderRotationRight.velocity" valueReference="5448" description="Joint velocity of q13 (shoulderRotationRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 471 -->
    <ScalarVariable name="joint.shoulderRotationRight.acceleration" valueReference="5449" description="Joint acceleration of q13 (shoulderRotationRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 472 -->
    <ScalarVariable name="joint.shoulderRotationRight.torque" valueReference="5450" description="Joint torque of q13 (shoulderRotationRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 473 -->
    <ScalarVariable name="joint.elbowFlexionRight.angle" valueReference="5451" description="Joint angle q14 (elbowFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 474 -->
    <ScalarVariable name="joint.elbowFlexionRight.velocity" valueReference="5452" description="Joint velocity of q14 (elbowFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 475 -->
    <ScalarVariable name="joint.elbowFlexionRight.acceleration" valueReference="5453" description="Joint acceleration of q14 (elbowFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 476 -->
    <ScalarVariable name="joint.elbowFlexionRight.torque" valueReference="5454" description="Joint torque of q14 (elbowFlexionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 477 -->
    <ScalarVariable name="joint.forearmPronationRight.angle" valueReference="5455" description="Joint angle q15 (forearmPronationRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 478 -->
    <ScalarVariable name="joint.forearmPronationRight.velocity" valueReference="5456" description="Joint velocity of q15 (forearmPronationRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 479 -->
    <ScalarVariable name="joint.forearmPronationRight.acceleration" valueReference="5457" description="Joint acceleration of q15 (forearmPronationRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 480 -->
    <ScalarVariable name="joint.forearmPronationRight.torque" valueReference="5458" description="Joint torque of q15 (forearmPronationRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 481 -->
    <ScalarVariable name="joint.wristFlexionRight.angle" valueReference="5459" description="Joint angle q16 (wristFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 482 -->
    <ScalarVariable name="joint.wristFlexionRight.velocity" valueReference="5460" description="Joint velocity of q16 (wristFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 483 -->
    <ScalarVariable name="joint.wristFlexionRight.acceleration" valueReference="5461" description="Joint acceleration of q16 (wristFlexionRight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 484 -->
    <ScalarVariable name="joint.wristFlexionRight.torque" valueReference="5462" description="Joint torque of q16 (wristFlexionRight), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 485 -->
    <ScalarVariable name="joint.shoulderFlexionLeft.angle" valueReference="5463" description="Joint angle q17 (shoulderFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 486 -->
    <ScalarVariable name="joint.shoulderFlexionLeft.velocity" valueReference="5464" description="Joint velocity of q17 (shoulderFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 487 -->
    <ScalarVariable name="joint.shoulderFlexionLeft.acceleration" valueReference="5465" description="Joint acceleration of q17 (shoulderFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 488 -->
    <ScalarVariable name="joint.shoulderFlexionLeft.torque" valueReference="5466" description="Joint torque of q17 (shoulderFlexionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 489 -->
    <ScalarVariable name="joint.shoulderAbductionLeft.angle" valueReference="5467" description="Joint angle q18 (shoulderAbductionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 490 -->
    <ScalarVariable name="joint.shoulderAbductionLeft.velocity" valueReference="5468" description="Joint velocity of q18 (shoulderAbductionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 491 -->
    <ScalarVariable name="joint.shoulderAbductionLeft.acceleration" valueReference="5469" description="Joint acceleration of q18 (shoulderAbductionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 492 -->
    <ScalarVariable name="joint.shoulderAbductionLeft.torque" valueReference="5470" description="Joint torque of q18 (shoulderAbductionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 493 -->
    <ScalarVariable name="joint.shoulderRotationLeft.angle" valueReference="5471" description="Joint angle q19 (shoulderRotationLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 494 -->
    <ScalarVariable name="joint.shoulderRotationLeft.velocity" valueReference="5472" description="Joint velocity of q19 (shoulderRotationLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 495 -->
    <ScalarVariable name="joint.shoulderRotationLeft.acceleration" valueReference="5473" description="Joint acceleration of q19 (shoulderRotationLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 496 -->
    <ScalarVariable name="joint.shoulderRotationLeft.torque" valueReference="5474" description="Joint torque of q19 (shoulderRotationLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 497 -->
    <ScalarVariable name="joint.elbowFlexionLeft.angle" valueReference="5475" description="Joint angle q20 (elbowFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 498 -->
    <ScalarVariable name="joint.elbowFlexionLeft.velocity" valueReference="5476" description="Joint velocity of q20 (elbowFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 499 -->
    <ScalarVariable name="joint.elbowFlexionLeft.acceleration" valueReference="5477" description="Joint acceleration of q20 (elbowFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 500 -->
    <ScalarVariable name="joint.elbowFlexionLeft.torque" valueReference="5478" description="Joint torque of q20 (elbowFlexionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 501 -->
    <ScalarVariable name="joint.forearmPronationLeft.angle" valueReference="5479" description="Joint angle q21 (forearmPronationLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 502 -->
    <ScalarVariable name="joint.forearmPronationLeft.velocity" valueReference="5480" description="Joint velocity of q21 (forearmPronationLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 503 -->
    <ScalarVariable name="joint.forearmPronationLeft.acceleration" valueReference="5481" description="Joint acceleration of q21 (forearmPronationLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 504 -->
    <ScalarVariable name="joint.forearmPronationLeft.torque" valueReference="5482" description="Joint torque of q21 (forearmPronationLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 505 -->
    <ScalarVariable name="joint.wristFlexionLeft.angle" valueReference="5483" description="Joint angle q22 (wristFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 506 -->
    <ScalarVariable name="joint.wristFlexionLeft.velocity" valueReference="5484" description="Joint velocity of q22 (wristFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 507 -->
    <ScalarVariable name="joint.wristFlexionLeft.acceleration" valueReference="5485" description="Joint acceleration of q22 (wristFlexionLeft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- Index 508 -->
    <ScalarVariable name="joint.wristFlexionLeft.torque" valueReference="5486" description="Joint torque of q22 (wristFlexionLeft), recursive Newton-Euler" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 509 -->
    <ScalarVariable name="power.ropeRight" valueReference="5600" description="Power delivered by the right rope to its pulley" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 510 -->
    <ScalarVariable name="power.ropeLeft" valueReference="5601" description="Power delivered by the left rope to its pulley" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 511 -->
    <ScalarVariable name="power.brake" valueReference="5602" description="Power dissipated by the air brake (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 512 -->
    <ScalarVariable name="power.joints" valueReference="5603" description="Net mechanical power of the joint torques" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 513 -->
    <ScalarVariable name="power.tipRight" valueReference="5604" description="Power the right paddle tip delivers to its rope, tension times the rate of the rope length (equals power.ropeRight with rigid ropes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 514 -->
    <ScalarVariable name="power.tipLeft" valueReference="5605" description="Power the left paddle tip delivers to its rope, tension times the rate of the rope length (equals power.ropeLeft with rigid ropes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 515 -->
    <ScalarVariable name="power.ropeDamping" valueReference="5606" description="Power dissipated in the compliant ropes (&gt;= 0; 0 with rigid ropes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- Index 516 -->
    <ScalarVariable name="diagnostics.taskResidual" valueReference="5700" description="Norm of the inverse-kinematics task residual" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 517 -->
    <ScalarVariable name="diagnostics.ropeSlack" valueReference="5701" description="True while a rope is slack: with rigid ropes a negative tension (the taut-rope assumption fails), with compliant ropes a rope that carries no force" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 518 -->
    <ScalarVariable name="diagnostics.seatLift" valueReference="5702" description="True while the seat&apos;s vertical force is negative (the unilateral seat would lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 519 -->
    <ScalarVariable name="diagnostics.ikJumps" valueReference="5703" description="Number of inverse-kinematics branch jumps (folds) detected since the start" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 520 -->
    <ScalarVariable name="diagnostics.contactSingular" valueReference="5704" description="True while the contact system of contact.model = 0 is singular (seat point and ankles collinear): the contact forces are then the least-squares distribution" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 521 -->
    <ScalarVariable name="diagnostics.ikArtefacts" valueReference="5705" description="Number of excursions of a joint acceleration (q1...q22) above 300 rad/s^2 since the start, whatever the task source: no paddler&apos;s joint accelerates so fast, so each is an artefact of the motion&apos;s resolution (a snapped joint), logged once per excursion" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 522 -->
    <ScalarVariable name="athlete.com.acceleration.x" valueReference="5800" description="Acceleration of the paddler-and-paddle centre of mass relative to the trolley frame T, x (exact, from the joint accelerations)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 523 -->
    <ScalarVariable name="athlete.com.acceleration.y" valueReference="5801" description="Acceleration of the paddler-and-paddle centre of mass relative to the trolley frame T, y (exact, from the joint accelerations)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 524 -->
    <ScalarVariable name="athlete.com.acceleration.z" valueReference="5802" description="Acceleration of the paddler-and-paddle centre of mass relative to the trolley frame T, z (exact, from the joint accelerations)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 525 -->
    <ScalarVariable name="force.seat.momentX" valueReference="5803" description="Seat roll (about x) moment on the pelvis, W (constrained contact model; 0 with the pseudo-inverse)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 526 -->
    <ScalarVariable name="force.seat.momentZ" valueReference="5804" description="Seat yaw (about z) moment on the pelvis, W (constrained contact model; 0 with the pseudo-inverse)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 527 -->
    <ScalarVariable name="diagnostics.ikConditioning" valueReference="5805" description="Smallest eigenvalue of the inverse-kinematics criterion&apos;s reduced Hessian on the task manifold (goes to 0 at a fold): of the whole-cycle problem, the same at every instant (ik.resolution = 1), or of the pointwise criterion at this instant (ik.resolution = 0)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- Index 528 -->
    <ScalarVariable name="diagnostics.contactViolation" valueReference="5806" description="Largest violation of the contact constraints (unilateral seat, friction pyramids, strap, seat roll capacity) by the distribution in use: 0 when they all hold; with the pseudo-inverse (contact.model = 0), which ignores them, how far it is from admissible" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="312" dependencies="312 313 315 316"/>
      <Unknown index="313" dependencies="312 313 315 316"/>
      <Unknown index="314" dependencies="312 313 315 316"/>
      <Unknown index="315" dependencies="312 313 315 316"/>
      <Unknown index="316" dependencies="312 313 315 316"/>
      <Unknown index="317" dependencies="312 313 315 316"/>
      <Unknown index="318" dependencies="312 313 315 316"/>
      <Unknown index="319" dependencies="312 313 315 316"/>
      <Unknown index="320" dependencies="312 313 315 316"/>
      <Unknown index="321" dependencies="312 313 315 316"/>
      <Unknown index="322" dependencies="312 313 315 316"/>
      <Unknown index="323" dependencies="312 313 315 316"/>
      <Unknown index="324" dependencies="312 313 315 316"/>
      <Unknown index="325" dependencies="312 313 315 316"/>
      <Unknown index="326" dependencies="312 313 315 316"/>
      <Unknown index="327" dependencies="312 313 315 316"/>
      <Unknown index="328" dependencies="312 313 315 316"/>
      <Unknown index="329" dependencies="312 313 315 316"/>
      <Unknown index="330" dependencies="312 313 315 316"/>
      <Unknown index="331" dependencies="312 313 315 316"/>
      <Unknown index="332" dependencies="312 313 315 316"/>
      <Unknown index="333" dependencies="312 313 315 316"/>
      <Unknown index="334" dependencies="312 313 315 316"/>
      <Unknown index="335" dependencies="312 313 315 316"/>
      <Unknown index="336" dependencies="312 313 315 316"/>
      <Unknown index="337" dependencies="312 313 315 316"/>
      <Unknown index="338" dependencies="312 313 315 316"/>
      <Unknown index="339" dependencies="312 313 315 316"/>
      <Unknown index="340" dependencies="312 313 315 316"/>
      <Unknown index="341" dependencies="312 313 315 316"/>
      <Unknown index="342" dependencies="312 313 315 316"/>
      <Unknown index="343" dependencies="312 313 315 316"/>
      <Unknown index="344" dependencies="312 313 315 316"/>
      <Unknown index="345" dependencies="312 313 315 316"/>
      <Unknown index="346" dependencies="312 313 315 316"/>
      <Unknown index="347" dependencies="312 313 315 316"/>
      <Unknown index="348" dependencies="312 313 315 316"/>
      <Unknown index="349" dependencies="312 313 315 316"/>
      <Unknown index="350" dependencies="312 313 315 316"/>
      <Unknown index="351" dependencies="312 313 315 316"/>
      <Unknown index="352" dependencies="312 313 315 316"/>
      <Unknown index="353" dependencies="312 313 315 316"/>
      <Unknown index="354" dependencies="312 313 315 316"/>
      <Unknown index="355" dependencies="312 313 315 316"/>
      <Unknown index="356" dependencies="312 313 315 316"/>
      <Unknown index="357" dependencies="312 313 315 316"/>
      <Unknown index="358" dependencies="312 313 315 316"/>
      <Unknown index="359" dependencies="312 313 315 316"/>
      <Unknown index="360" dependencies="312 313 315 316"/>
      <Unknown index="361" dependencies="312 313 315 316"/>
      <Unknown index="362" dependencies="312 313 315 316"/>
      <Unknown index="363" dependencies="312 313 315 316"/>
      <Unknown index="364" dependencies="312 313 315 316"/>
      <Unknown index="365" dependencies="312 313 315 316"/>
      <Unknown index="366" dependencies="312 313 315 316"/>
      <Unknown index="367" dependencies="312 313 315 316"/>
      <Unknown index="368" dependencies="312 313 315 316"/>
      <Unknown index="369" dependencies="312 313 315 316"/>
      <Unknown index="370" dependencies="312 313 315 316"/>
      <Unknown index="371" dependencies="312 313 315 316"/>
      <Unknown index="372" dependencies="312 313 315 316"/>
      <Unknown index="373" dependencies="312 313 315 316"/>
      <Unknown index="374" dependencies="312 313 315 316"/>
      <Unknown index="375" dependencies="312 313 315 316"/>
      <Unknown index="376" dependencies="312 313 315 316"/>
      <Unknown index="377" dependencies="312 313 315 316"/>
      <Unknown index="378" dependencies="312 313 315 316"/>
      <Unknown index="379" dependencies="312 313 315 316"/>
      <Unknown index="380" dependencies="312 313 315 316"/>
      <Unknown index="381" dependencies="312 313 315 316"/>
      <Unknown index="382" dependencies="312 313 315 316"/>
      <Unknown index="383" dependencies="312 313 315 316"/>
      <Unknown index="384" dependencies="312 313 315 316"/>
      <Unknown index="385" dependencies="312 313 315 316"/>
      <Unknown index="386" dependencies="312 313 315 316"/>
      <Unknown index="387" dependencies="312 313 315 316"/>
      <Unknown index="388" dependencies="312 313 315 316"/>
      <Unknown index="389" dependencies="312 313 315 316"/>
      <Unknown index="390" dependencies="312 313 315 316"/>
      <Unknown index="391" dependencies="312 313 315 316"/>
      <Unknown index="392" dependencies="312 313 315 316"/>
      <Unknown index="393" dependencies="312 313 315 316"/>
      <Unknown index="394" dependencies="312 313 315 316"/>
      <Unknown index="395" dependencies="312 313 315 316"/>
      <Unknown index="396" dependencies="312 313 315 316"/>
      <Unknown index="397" dependencies="312 313 315 316"/>
      <Unknown index="398" dependencies="312 313 315 316"/>
      <Unknown index="399" dependencies="312 313 315 316"/>
      <Unknown index="400" dependencies="312 313 315 316"/>
      <Unknown index="401" dependencies="312 313 315 316"/>
      <Unknown index="402" dependencies="312 313 315 316"/>
      <Unknown index="403" dependencies="312 313 315 316"/>
      <Unknown index="404" dependencies="312 313 315 316"/>
      <Unknown index="405" dependencies="312 313 315 316"/>
      <Unknown index="406" dependencies="312 313 315 316"/>
      <Unknown index="407" dependencies="312 313 315 316"/>
      <Unknown index="408" dependencies="312 313 315 316"/>
      <Unknown index="409" dependencies="312 313 315 316"/>
      <Unknown index="410" dependencies="312 313 315 316"/>
      <Unknown index="411" dependencies="312 313 315 316"/>
      <Unknown index="412" dependencies="312 313 315 316"/>
      <Unknown index="413" dependencies="312 313 315 316"/>
      <Unknown index="414" dependencies="312 313 315 316"/>
      <Unknown index="415" dependencies="312 313 315 316"/>
      <Unknown index="416" dependencies="312 313 315 316"/>
      <Unknown index="417" dependencies="312 313 315 316"/>
      <Unknown index="418" dependencies="312 313 315 316"/>
      <Unknown index="419" dependencies="312 313 315 316"/>
      <Unknown index="420" dependencies="312 313 315 316"/>
      <Unknown index="421" dependencies="312 313 315 316"/>
      <Unknown index="422" dependencies="312 313 315 316"/>
      <Unknown index="423" dependencies="312 313 315 316"/>
      <Unknown index="424" dependencies="312 313 315 316"/>
      <Unknown index="425" dependencies="312 313 315 316"/>
      <Unknown index="426" dependencies="312 313 315 316"/>
      <Unknown index="427" dependencies="312 313 315 316"/>
      <Unknown index="428" dependencies="312 313 315 316"/>
      <Unknown index="429" dependencies="312 313 315 316"/>
      <Unknown index="430" dependencies="312 313 315 316"/>
      <Unknown index="431" dependencies="312 313 315 316"/>
      <Unknown index="432" dependencies="312 313 315 316"/>
      <Unknown index="433" dependencies="312 313 315 316"/>
      <Unknown index="434" dependencies="312 313 315 316"/>
      <Unknown index="435" dependencies="312 313 315 316"/>
      <Unknown index="436" dependencies="312 313 315 316"/>
      <Unknown index="437" dependencies="312 313 315 316"/>
      <Unknown index="438" dependencies="312 313 315 316"/>
      <Unknown index="439" dependencies="312 313 315 316"/>
      <Unknown index="440" dependencies="312 313 315 316"/>
      <Unknown index="441" dependencies="312 313 315 316"/>
      <Unknown index="442" dependencies="312 313 315 316"/>
      <Unknown index="443" dependencies="312 313 315 316"/>
      <Unknown index="444" dependencies="312 313 315 316"/>
      <Unknown index="445" dependencies="312 313 315 316"/>
      <Unknown index="446" dependencies="312 313 315 316"/>
      <Unknown index="447" dependencies="312 313 315 316"/>
      <Unknown index="448" dependencies="312 313 315 316"/>
      <Unknown index="449" dependencies="312 313 315 316"/>
      <Unknown index="450" dependencies="312 313 315 316"/>
      <Unknown index="451" dependencies="312 313 315 316"/>
      <Unknown index="452" dependencies="312 313 315 316"/>
      <Unknown index="453" dependencies="312 313 315 316"/>
      <Unknown index="454" dependencies="312 313 315 316"/>
      <Unknown index="455" dependencies="312 313 315 316"/>
      <Unknown index="456" dependencies="312 313 315 316"/>
      <Unknown index="457" dependencies="312 313 315 316"/>
      <Unknown index="458" dependencies="312 313 315 316"/>
      <Unknown index="459" dependencies="312 313 315 316"/>
      <Unknown index="460" dependencies="312 313 315 316"/>
      <Unknown index="461" dependencies="312 313 315 316"/>
      <Unknown index="462" dependencies="312 313 315 316"/>
      <Unknown index="463" dependencies="312 313 315 316"/>
      <Unknown index="464" dependencies="312 313 315 316"/>
      <Unknown index="465" dependencies="312 313 315 316"/>
      <Unknown index="466" dependencies="312 313 315 316"/>
      <Unknown index="467" dependencies="312 313 315 316"/>
      <Unknown index="468" dependencies="312 313 315 316"/>
      <Unknown index="469" dependencies="312 313 315 316"/>
      <Unknown index="470" dependencies="312 313 315 316"/>
      <Unknown index="471" dependencies="312 313 315 316"/>
      <Unknown index="472" dependencies="312 313 315 316"/>
      <Unknown index="473" dependencies="312 313 315 316"/>
      <Unknown index="474" dependencies="312 313 315 316"/>
      <Unknown index="475" dependencies="312 313 315 316"/>
      <Unknown index="476" dependencies="312 313 315 316"/>
      <Unknown index="477" dependencies="312 313 315 316"/>
      <Unknown index="478" dependencies="312 313 315 316"/>
      <Unknown index="479" dependencies="312 313 315 316"/>
      <Unknown index="480" dependencies="312 313 315 316"/>
      <Unknown index="481" dependencies="312 313 315 316"/>
      <Unknown index="482" dependencies="312 313 315 316"/>
      <Unknown index="483" dependencies="312 313 315 316"/>
      <Unknown index="484" dependencies="312 313 315 316"/>
      <Unknown index="485" dependencies="312 313 315 316"/>
      <Unknown index="486" dependencies="312 313 315 316"/>
      <Unknown index="487" dependencies="312 313 315 316"/>
      <Unknown index="488" dependencies="312 313 315 316"/>
      <Unknown index="489" dependencies="312 313 315 316"/>
      <Unknown index="490" dependencies="312 313 315 316"/>
      <Unknown index="491" dependencies="312 313 315 316"/>
      <Unknown index="492" dependencies="312 313 315 316"/>
      <Unknown index="493" dependencies="312 313 315 316"/>
      <Unknown index="494" dependencies="312 313 315 316"/>
      <Unknown index="495" dependencies="312 313 315 316"/>
      <Unknown index="496" dependencies="312 313 315 316"/>
      <Unknown index="497" dependencies="312 313 315 316"/>
      <Unknown index="498" dependencies="312 313 315 316"/>
      <Unknown index="499" dependencies="312 313 315 316"/>
      <Unknown index="500" dependencies="312 313 315 316"/>
      <Unknown index="501" dependencies="312 313 315 316"/>
      <Unknown index="502" dependencies="312 313 315 316"/>
      <Unknown index="503" dependencies="312 313 315 316"/>
      <Unknown index="504" dependencies="312 313 315 316"/>
      <Unknown index="505" dependencies="312 313 315 316"/>
      <Unknown index="506" dependencies="312 313 315 316"/>
      <Unknown index="507" dependencies="312 313 315 316"/>
      <Unknown index="508" dependencies="312 313 315 316"/>
      <Unknown index="509" dependencies="312 313 315 316"/>
      <Unknown index="510" dependencies="312 313 315 316"/>
      <Unknown index="511" dependencies="312 313 315 316"/>
      <Unknown index="512" dependencies="312 313 315 316"/>
      <Unknown index="513" dependencies="312 313 315 316"/>
      <Unknown index="514" dependencies="312 313 315 316"/>
      <Unknown index="515" dependencies="312 313 315 316"/>
      <Unknown index="516" dependencies="312 313 315 316"/>
      <Unknown index="517" dependencies="312 313 315 316"/>
      <Unknown index="518" dependencies="312 313 315 316"/>
      <Unknown index="519" dependencies="312 313 315 316"/>
      <Unknown index="520" dependencies="312 313 315 316"/>
      <Unknown index="521" dependencies="312 313 315 316"/>
      <Unknown index="522" dependencies="312 313 315 316"/>
      <Unknown index="523" dependencies="312 313 315 316"/>
      <Unknown index="524" dependencies="312 313 315 316"/>
      <Unknown index="525" dependencies="312 313 315 316"/>
      <Unknown index="526" dependencies="312 313 315 316"/>
      <Unknown index="527" dependencies="312 313 315 316"/>
      <Unknown index="528" dependencies="312 313 315 316"/>
    </Outputs>
    <Derivatives>
      <Unknown index="313" dependencies="313"/>
      <Unknown index="314" dependencies="312 313"/>
      <Unknown index="316" dependencies="312 313 316"/>
      <Unknown index="323" dependencies="312 313 316"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
