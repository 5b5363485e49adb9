<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tankslosh.railcar" guid="{63f2746c-7b67-c7c9-588b-60ae9d409c82}" description="The thesis&apos;s rail tank car (Ch. 3), one car or a two-car train on the track of Table 3.1: takes each tank&apos;s liquid wrench, returns each tank&apos;s motion" author="tankslosh" version="0.1.0" generationTool="tankslosh fmi2 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="railcar" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Payload" description="What the tanks carry">
      <Enumeration>
        <Item name="liquid" value="1" description="A liquid FMU at the wrench ports; its initial weight sets the static loads"/>
        <Item name="rigid_water" value="2" description="The half-full tank of water as a rigid body welded in"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RailManeuver" description="How the train moves forward">
      <Enumeration>
        <Item name="constant_speed" value="1" description="The lead car&apos;s centre of mass held at maneuver.speed along the track"/>
        <Item name="traction" value="2" description="From rest at traction.acceleration to traction.speed, then constant"/>
        <Item name="braking" value="3" description="Free running from maneuver.speed, braked from brake.start"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Track" description="The track">
      <Enumeration>
        <Item name="table_3_1" value="1" description="The thesis&apos;s Table 3.1: spirals, 3 degree curve, reverse curve; 2800 ft"/>
        <Item name="tangent" value="2" description="Level straight track of track.length"/>
        <Item name="file" value="3" description="The track of track.file"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="BrakeSystem" description="The brake system">
      <Enumeration>
        <Item name="conventional" value="1" description="Pneumatic: the lead car, or car i after the signal&apos;s delay"/>
        <Item name="ecp" value="2" description="Electronically controlled pneumatic: every car at once"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard (a smaller step may succeed)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every call of the FMI API, with its arguments"/>
    <Category name="logModel" description="Messages of the model: solver statistics, adapted step sizes"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="cars" valueReference="0" description="Number of cars: 1 (car 2&apos;s ports present and inert) or 2 (coupled behind car 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="payload" valueReference="1" description="What the tanks carry: liquid = a liquid FMU at the wrench ports (its weight, the initial -wrench.f[3], sets the static loads); rigid_water = the half-full tank of water welded in (the car alone)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Payload" start="1"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="maneuver" valueReference="2" description="How the train moves forward (thesis Sec. 3.6)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RailManeuver" start="1"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="maneuver.speed" valueReference="0" description="Speed along the track: constant_speed&apos;s, braking&apos;s initial speed (thesis: 40, 60, 90 km/h curving; braking from 40 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="16.666666666666668"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="traction.acceleration" valueReference="1" description="traction: acceleration from rest (thesis: 0.3 m/s2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="10.0" start="0.3"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="traction.speed" valueReference="2" description="traction: the speed held once reached (thesis: 20 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="5.555555555555555"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="start" valueReference="3" description="Station of the lead car&apos;s centre at the start (Table 3.1: 15 m, on the first tangent)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="track" valueReference="3" description="The track: table_3_1 (the thesis&apos;s, built in), tangent (level and straight, track.length long) or file (track.file)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="1"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="track.length" valueReference="4" description="tangent: length of the track" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="track.file" valueReference="0" description="file: a track in the layout of Table 3.1 (scenes/tracks/thesis_table_3_1.txt documents it); relative paths from the current directory" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="wheel.profile" valueReference="1" description="Wheel profile file, two columns y z in mm (&apos;#&apos; comments); empty: the built-in 1:20 freight wheel (scenes/profiles/freight_wheel_1in20.txt)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="rail.profile" valueReference="2" description="Rail profile file, as wheel.profile; empty: the built-in UIC 60 (scenes/profiles/uic60.txt), laid at the track file&apos;s cant" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="contact.friction" valueReference="5" description="Coefficient of friction of wheel on rail (dry rail: 0.3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="brake.system" valueReference="4" description="braking: conventional (the lead car, or every car after the brake pipe&apos;s delay) or ECP (every car at once)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="BrakeSystem" start="1"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="brake.lead_only" valueReference="0" description="conventional: only the lead car brakes (the thesis&apos;s model); false: every car, car i after i L / brake.propagation_speed" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="brake.propagation_speed" valueReference="6" description="conventional without lead_only: the brake signal&apos;s speed along the train (0: no delay; 244 m/s = 800 ft/s, ALTRIOS)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="brake.build_up" valueReference="7" description="Brake cylinder build-up time, linear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="60.0" start="2.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="brake.ecp_skew" valueReference="8" description="ECP: car i applies i times this later (an asymmetry for studies)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="60.0" start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="brake.ratio" valueReference="9" description="A_b: brake force per gross weight and speed factor (0.090178: 40 -&gt; 5 km/h in 40 s, two cars, lead car only, as the thesis&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.090178"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="brake.release_speed" valueReference="10" description="Speed below which the brakes release (5 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="1.3888888888888888"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="brake.start" valueReference="11" description="Time after the first step at which the brakes apply" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="coupler.stiffness" valueReference="12" description="Coupler stiffness (thesis: 300 MN/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000.0" start="300000000.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="coupler.damping" valueReference="13" description="Coupler damping (thesis: 200 kN.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="200000.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="solver.step" valueReference="14" description="Internal step of the implicit generalized-alpha integrator (at most; communication steps are met exactly)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.1" start="0.002"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="solver.rho_inf" valueReference="15" description="Spectral radius at infinity of generalized-alpha" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="solver.reuse_jacobian" valueReference="1" description="Keep the Newton matrix from sub-step to sub-step within a communication step (each step starts from a fresh one, so restored states replay bit for bit); false: a fresh matrix every sub-step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="car[1].wrench.f[1]" valueReference="16" description="Car 1: Force of the liquid on the tank (world frame; ignored for a car the train lacks), x component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="car[1].wrench.f[2]" valueReference="17" description="Car 1: Force of the liquid on the tank (world frame; ignored for a car the train lacks), y component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="car[1].wrench.f[3]" valueReference="18" description="Car 1: Force of the liquid on the tank (world frame; ignored for a car the train lacks), z component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="car[1].wrench.t[1]" valueReference="19" description="Car 1: Torque of the liquid on the tank about its origin (world frame; ignored for a car the train lacks), x component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="car[1].wrench.t[2]" valueReference="20" description="Car 1: Torque of the liquid on the tank about its origin (world frame; ignored for a car the train lacks), y component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="car[1].wrench.t[3]" valueReference="21" description="Car 1: Torque of the liquid on the tank about its origin (world frame; ignored for a car the train lacks), z component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="car[1].tank.r[1]" valueReference="22" description="Car 1: Position of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="car[1].tank.r[2]" valueReference="23" description="Car 1: Position of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="car[1].tank.r[3]" valueReference="24" description="Car 1: Position of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="car[1].tank.q[1]" valueReference="25" description="Car 1: orientation quaternion of the tank frame, w (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="car[1].tank.q[2]" valueReference="26" description="Car 1: orientation quaternion of the tank frame, x (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="car[1].tank.q[3]" valueReference="27" description="Car 1: orientation quaternion of the tank frame, y (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="car[1].tank.q[4]" valueReference="28" description="Car 1: orientation quaternion of the tank frame, z (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="car[1].tank.v[1]" valueReference="29" description="Car 1: Velocity of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="car[1].tank.v[2]" valueReference="30" description="Car 1: Velocity of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="car[1].tank.v[3]" valueReference="31" description="Car 1: Velocity of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="car[1].tank.w[1]" valueReference="32" description="Car 1: Angular velocity of the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="car[1].tank.w[2]" valueReference="33" description="Car 1: Angular velocity of the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="car[1].tank.w[3]" valueReference="34" description="Car 1: Angular velocity of the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="car[1].tank.a[1]" valueReference="35" description="Car 1: Acceleration of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="car[1].tank.a[2]" valueReference="36" description="Car 1: Acceleration of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="car[1].tank.a[3]" valueReference="37" description="Car 1: Acceleration of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="car[1].tank.dw[1]" valueReference="38" description="Car 1: Angular acceleration of the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="car[1].tank.dw[2]" valueReference="39" description="Car 1: Angular acceleration of the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="car[1].tank.dw[3]" valueReference="40" description="Car 1: Angular acceleration of the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="car[2].wrench.f[1]" valueReference="41" description="Car 2: Force of the liquid on the tank (world frame; ignored for a car the train lacks), x component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="car[2].wrench.f[2]" valueReference="42" description="Car 2: Force of the liquid on the tank (world frame; ignored for a car the train lacks), y component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="car[2].wrench.f[3]" valueReference="43" description="Car 2: Force of the liquid on the tank (world frame; ignored for a car the train lacks), z component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="car[2].wrench.t[1]" valueReference="44" description="Car 2: Torque of the liquid on the tank about its origin (world frame; ignored for a car the train lacks), x component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="car[2].wrench.t[2]" valueReference="45" description="Car 2: Torque of the liquid on the tank about its origin (world frame; ignored for a car the train lacks), y component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="car[2].wrench.t[3]" valueReference="46" description="Car 2: Torque of the liquid on the tank about its origin (world frame; ignored for a car the train lacks), z component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="car[2].tank.r[1]" valueReference="47" description="Car 2: Position of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="car[2].tank.r[2]" valueReference="48" description="Car 2: Position of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="car[2].tank.r[3]" valueReference="49" description="Car 2: Position of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="car[2].tank.q[1]" valueReference="50" description="Car 2: orientation quaternion of the tank frame, w (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="car[2].tank.q[2]" valueReference="51" description="Car 2: orientation quaternion of the tank frame, x (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="car[2].tank.q[3]" valueReference="52" description="Car 2: orientation quaternion of the tank frame, y (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="car[2].tank.q[4]" valueReference="53" description="Car 2: orientation quaternion of the tank frame, z (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="car[2].tank.v[1]" valueReference="54" description="Car 2: Velocity of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="car[2].tank.v[2]" valueReference="55" description="Car 2: Velocity of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="car[2].tank.v[3]" valueReference="56" description="Car 2: Velocity of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="car[2].tank.w[1]" valueReference="57" description="Car 2: Angular velocity of the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="car[2].tank.w[2]" valueReference="58" description="Car 2: Angular velocity of the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="car[2].tank.w[3]" valueReference="59" description="Car 2: Angular velocity of the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="car[2].tank.a[1]" valueReference="60" description="Car 2: Acceleration of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="car[2].tank.a[2]" valueReference="61" description="Car 2: Acceleration of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="car[2].tank.a[3]" valueReference="62" description="Car 2: Acceleration of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="car[2].tank.dw[1]" valueReference="63" description="Car 2: Angular acceleration of the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="car[2].tank.dw[2]" valueReference="64" description="Car 2: Angular acceleration of the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="car[2].tank.dw[3]" valueReference="65" description="Car 2: Angular acceleration of the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="car[1].station" valueReference="66" description="Car 1: station of the car body&apos;s centre of mass along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="car[1].speed" valueReference="67" description="Car 1: speed of the car body along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="car[1].lateral" valueReference="68" description="Car 1: lateral offset of the tank origin from the track centre line, in the track plane, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="car[1].brake.force" valueReference="69" description="Car 1: braking force of its four wheelsets" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="car[1].track.bank" valueReference="70" description="Car 1: bank of the track at the car&apos;s station, the roll of the track plane about the track&apos;s direction of travel, right-handed: -asin(h/G), negative where the right rail is raised (Table 3.1&apos;s left-hand curve)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="car[1].track.q[1]" valueReference="71" description="Car 1: orientation quaternion of the track frame at the car&apos;s station, w (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="car[1].track.q[2]" valueReference="72" description="Car 1: orientation quaternion of the track frame at the car&apos;s station, x (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="car[1].track.q[3]" valueReference="73" description="Car 1: orientation quaternion of the track frame at the car&apos;s station, y (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="car[1].track.q[4]" valueReference="74" description="Car 1: orientation quaternion of the track frame at the car&apos;s station, z (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="car[1].wheelset[1].lateral" valueReference="75" description="Car 1, wheelset 1 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="car[1].wheelset[1].yaw" valueReference="76" description="Car 1, wheelset 1: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].tread.normal" valueReference="77" description="Car 1, wheelset 1, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].tread.lateral" valueReference="78" description="Car 1, wheelset 1, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].flange.normal" valueReference="79" description="Car 1, wheelset 1, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].flange.lateral" valueReference="80" description="Car 1, wheelset 1, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].vertical" valueReference="81" description="Car 1, wheelset 1, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].lateral" valueReference="82" description="Car 1, wheelset 1, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].l_over_v" valueReference="83" description="Car 1, wheelset 1, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].unloading" valueReference="84" description="Car 1, wheelset 1, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[1].lift" valueReference="85" description="Car 1, wheelset 1, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].tread.normal" valueReference="86" description="Car 1, wheelset 1, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].tread.lateral" valueReference="87" description="Car 1, wheelset 1, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].flange.normal" valueReference="88" description="Car 1, wheelset 1, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].flange.lateral" valueReference="89" description="Car 1, wheelset 1, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].vertical" valueReference="90" description="Car 1, wheelset 1, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].lateral" valueReference="91" description="Car 1, wheelset 1, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].l_over_v" valueReference="92" description="Car 1, wheelset 1, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].unloading" valueReference="93" description="Car 1, wheelset 1, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="car[1].wheelset[1].wheel[2].lift" valueReference="94" description="Car 1, wheelset 1, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="car[1].wheelset[2].lateral" valueReference="95" description="Car 1, wheelset 2 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="car[1].wheelset[2].yaw" valueReference="96" description="Car 1, wheelset 2: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].tread.normal" valueReference="97" description="Car 1, wheelset 2, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].tread.lateral" valueReference="98" description="Car 1, wheelset 2, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].flange.normal" valueReference="99" description="Car 1, wheelset 2, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].flange.lateral" valueReference="100" description="Car 1, wheelset 2, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].vertical" valueReference="101" description="Car 1, wheelset 2, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].lateral" valueReference="102" description="Car 1, wheelset 2, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].l_over_v" valueReference="103" description="Car 1, wheelset 2, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].unloading" valueReference="104" description="Car 1, wheelset 2, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[1].lift" valueReference="105" description="Car 1, wheelset 2, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].tread.normal" valueReference="106" description="Car 1, wheelset 2, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].tread.lateral" valueReference="107" description="Car 1, wheelset 2, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].flange.normal" valueReference="108" description="Car 1, wheelset 2, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].flange.lateral" valueReference="109" description="Car 1, wheelset 2, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].vertical" valueReference="110" description="Car 1, wheelset 2, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].lateral" valueReference="111" description="Car 1, wheelset 2, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].l_over_v" valueReference="112" description="Car 1, wheelset 2, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].unloading" valueReference="113" description="Car 1, wheelset 2, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="car[1].wheelset[2].wheel[2].lift" valueReference="114" description="Car 1, wheelset 2, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="car[1].wheelset[3].lateral" valueReference="115" description="Car 1, wheelset 3 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="car[1].wheelset[3].yaw" valueReference="116" description="Car 1, wheelset 3: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].tread.normal" valueReference="117" description="Car 1, wheelset 3, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].tread.lateral" valueReference="118" description="Car 1, wheelset 3, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].flange.normal" valueReference="119" description="Car 1, wheelset 3, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].flange.lateral" valueReference="120" description="Car 1, wheelset 3, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].vertical" valueReference="121" description="Car 1, wheelset 3, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].lateral" valueReference="122" description="Car 1, wheelset 3, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].l_over_v" valueReference="123" description="Car 1, wheelset 3, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].unloading" valueReference="124" description="Car 1, wheelset 3, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[1].lift" valueReference="125" description="Car 1, wheelset 3, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].tread.normal" valueReference="126" description="Car 1, wheelset 3, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].tread.lateral" valueReference="127" description="Car 1, wheelset 3, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].flange.normal" valueReference="128" description="Car 1, wheelset 3, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].flange.lateral" valueReference="129" description="Car 1, wheelset 3, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].vertical" valueReference="130" description="Car 1, wheelset 3, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].lateral" valueReference="131" description="Car 1, wheelset 3, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].l_over_v" valueReference="132" description="Car 1, wheelset 3, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].unloading" valueReference="133" description="Car 1, wheelset 3, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="car[1].wheelset[3].wheel[2].lift" valueReference="134" description="Car 1, wheelset 3, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="car[1].wheelset[4].lateral" valueReference="135" description="Car 1, wheelset 4 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="car[1].wheelset[4].yaw" valueReference="136" description="Car 1, wheelset 4: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].tread.normal" valueReference="137" description="Car 1, wheelset 4, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].tread.lateral" valueReference="138" description="Car 1, wheelset 4, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].flange.normal" valueReference="139" description="Car 1, wheelset 4, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].flange.lateral" valueReference="140" description="Car 1, wheelset 4, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].vertical" valueReference="141" description="Car 1, wheelset 4, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].lateral" valueReference="142" description="Car 1, wheelset 4, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].l_over_v" valueReference="143" description="Car 1, wheelset 4, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].unloading" valueReference="144" description="Car 1, wheelset 4, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[1].lift" valueReference="145" description="Car 1, wheelset 4, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].tread.normal" valueReference="146" description="Car 1, wheelset 4, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].tread.lateral" valueReference="147" description="Car 1, wheelset 4, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].flange.normal" valueReference="148" description="Car 1, wheelset 4, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].flange.lateral" valueReference="149" description="Car 1, wheelset 4, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].vertical" valueReference="150" description="Car 1, wheelset 4, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].lateral" valueReference="151" description="Car 1, wheelset 4, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].l_over_v" valueReference="152" description="Car 1, wheelset 4, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].unloading" valueReference="153" description="Car 1, wheelset 4, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="car[1].wheelset[4].wheel[2].lift" valueReference="154" description="Car 1, wheelset 4, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="car[2].station" valueReference="155" description="Car 2: station of the car body&apos;s centre of mass along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="car[2].speed" valueReference="156" description="Car 2: speed of the car body along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="car[2].lateral" valueReference="157" description="Car 2: lateral offset of the tank origin from the track centre line, in the track plane, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="car[2].brake.force" valueReference="158" description="Car 2: braking force of its four wheelsets" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="car[2].track.bank" valueReference="159" description="Car 2: bank of the track at the car&apos;s station, the roll of the track plane about the track&apos;s direction of travel, right-handed: -asin(h/G), negative where the right rail is raised (Table 3.1&apos;s left-hand curve)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="car[2].track.q[1]" valueReference="160" description="Car 2: orientation quaternion of the track frame at the car&apos;s station, w (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="car[2].track.q[2]" valueReference="161" description="Car 2: orientation quaternion of the track frame at the car&apos;s station, x (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="car[2].track.q[3]" valueReference="162" description="Car 2: orientation quaternion of the track frame at the car&apos;s station, y (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="car[2].track.q[4]" valueReference="163" description="Car 2: orientation quaternion of the track frame at the car&apos;s station, z (scalar first, track to world; axes: along the track, left in the banked track plane, normal to it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="car[2].wheelset[1].lateral" valueReference="164" description="Car 2, wheelset 1 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="car[2].wheelset[1].yaw" valueReference="165" description="Car 2, wheelset 1: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].tread.normal" valueReference="166" description="Car 2, wheelset 1, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].tread.lateral" valueReference="167" description="Car 2, wheelset 1, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].flange.normal" valueReference="168" description="Car 2, wheelset 1, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].flange.lateral" valueReference="169" description="Car 2, wheelset 1, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].vertical" valueReference="170" description="Car 2, wheelset 1, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].lateral" valueReference="171" description="Car 2, wheelset 1, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].l_over_v" valueReference="172" description="Car 2, wheelset 1, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].unloading" valueReference="173" description="Car 2, wheelset 1, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[1].lift" valueReference="174" description="Car 2, wheelset 1, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].tread.normal" valueReference="175" description="Car 2, wheelset 1, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].tread.lateral" valueReference="176" description="Car 2, wheelset 1, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].flange.normal" valueReference="177" description="Car 2, wheelset 1, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].flange.lateral" valueReference="178" description="Car 2, wheelset 1, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].vertical" valueReference="179" description="Car 2, wheelset 1, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].lateral" valueReference="180" description="Car 2, wheelset 1, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].l_over_v" valueReference="181" description="Car 2, wheelset 1, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].unloading" valueReference="182" description="Car 2, wheelset 1, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="car[2].wheelset[1].wheel[2].lift" valueReference="183" description="Car 2, wheelset 1, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="car[2].wheelset[2].lateral" valueReference="184" description="Car 2, wheelset 2 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="car[2].wheelset[2].yaw" valueReference="185" description="Car 2, wheelset 2: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].tread.normal" valueReference="186" description="Car 2, wheelset 2, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].tread.lateral" valueReference="187" description="Car 2, wheelset 2, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].flange.normal" valueReference="188" description="Car 2, wheelset 2, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].flange.lateral" valueReference="189" description="Car 2, wheelset 2, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].vertical" valueReference="190" description="Car 2, wheelset 2, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].lateral" valueReference="191" description="Car 2, wheelset 2, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].l_over_v" valueReference="192" description="Car 2, wheelset 2, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].unloading" valueReference="193" description="Car 2, wheelset 2, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[1].lift" valueReference="194" description="Car 2, wheelset 2, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].tread.normal" valueReference="195" description="Car 2, wheelset 2, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].tread.lateral" valueReference="196" description="Car 2, wheelset 2, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].flange.normal" valueReference="197" description="Car 2, wheelset 2, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].flange.lateral" valueReference="198" description="Car 2, wheelset 2, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].vertical" valueReference="199" description="Car 2, wheelset 2, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].lateral" valueReference="200" description="Car 2, wheelset 2, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].l_over_v" valueReference="201" description="Car 2, wheelset 2, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].unloading" valueReference="202" description="Car 2, wheelset 2, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="car[2].wheelset[2].wheel[2].lift" valueReference="203" description="Car 2, wheelset 2, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="car[2].wheelset[3].lateral" valueReference="204" description="Car 2, wheelset 3 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="car[2].wheelset[3].yaw" valueReference="205" description="Car 2, wheelset 3: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].tread.normal" valueReference="206" description="Car 2, wheelset 3, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].tread.lateral" valueReference="207" description="Car 2, wheelset 3, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].flange.normal" valueReference="208" description="Car 2, wheelset 3, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].flange.lateral" valueReference="209" description="Car 2, wheelset 3, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].vertical" valueReference="210" description="Car 2, wheelset 3, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].lateral" valueReference="211" description="Car 2, wheelset 3, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].l_over_v" valueReference="212" description="Car 2, wheelset 3, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].unloading" valueReference="213" description="Car 2, wheelset 3, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[1].lift" valueReference="214" description="Car 2, wheelset 3, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].tread.normal" valueReference="215" description="Car 2, wheelset 3, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].tread.lateral" valueReference="216" description="Car 2, wheelset 3, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].flange.normal" valueReference="217" description="Car 2, wheelset 3, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].flange.lateral" valueReference="218" description="Car 2, wheelset 3, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].vertical" valueReference="219" description="Car 2, wheelset 3, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].lateral" valueReference="220" description="Car 2, wheelset 3, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].l_over_v" valueReference="221" description="Car 2, wheelset 3, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].unloading" valueReference="222" description="Car 2, wheelset 3, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="car[2].wheelset[3].wheel[2].lift" valueReference="223" description="Car 2, wheelset 3, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="car[2].wheelset[4].lateral" valueReference="224" description="Car 2, wheelset 4 (from the front): lateral displacement from the track centre line, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="car[2].wheelset[4].yaw" valueReference="225" description="Car 2, wheelset 4: yaw relative to the track, nose left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].tread.normal" valueReference="226" description="Car 2, wheelset 4, left wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].tread.lateral" valueReference="227" description="Car 2, wheelset 4, left wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].flange.normal" valueReference="228" description="Car 2, wheelset 4, left wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].flange.lateral" valueReference="229" description="Car 2, wheelset 4, left wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].vertical" valueReference="230" description="Car 2, wheelset 4, left wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].lateral" valueReference="231" description="Car 2, wheelset 4, left wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].l_over_v" valueReference="232" description="Car 2, wheelset 4, left wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].unloading" valueReference="233" description="Car 2, wheelset 4, left wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[1].lift" valueReference="234" description="Car 2, wheelset 4, left wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].tread.normal" valueReference="235" description="Car 2, wheelset 4, right wheel: Normal force of the tread contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].tread.lateral" valueReference="236" description="Car 2, wheelset 4, right wheel: Lateral force of the tread patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].flange.normal" valueReference="237" description="Car 2, wheelset 4, right wheel: Normal force of the flange contact patch (0 while the flange does not touch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].flange.lateral" valueReference="238" description="Car 2, wheelset 4, right wheel: Lateral force of the flange patch on the rail (track plane, outwards positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].vertical" valueReference="239" description="Car 2, wheelset 4, right wheel: Vertical force Q of the wheel on the rail (normal to the track plane, downwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].lateral" valueReference="240" description="Car 2, wheelset 4, right wheel: Lateral force L of the wheel on the rail (track plane, outwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].l_over_v" valueReference="241" description="Car 2, wheelset 4, right wheel: Derailment quotient L/Q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].unloading" valueReference="242" description="Car 2, wheelset 4, right wheel: Wheel unloading (Q0 - Q)/Q0 against the static wheel load Q0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="car[2].wheelset[4].wheel[2].lift" valueReference="243" description="Car 2, wheelset 4, right wheel: Lift of the tape line above the rail (5 mm ends the step: derailment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="coupler.force" valueReference="244" description="Force of the coupler between car 1 and car 2, tension positive (0 with one car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="traction.force" valueReference="245" description="Driving force of the trajectory constraint on the lead car along the track (0 in braking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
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
      <Unknown index="46" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="47" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="48" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="49" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="50" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="51" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="72" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="73" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="74" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="75" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="76" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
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
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies="27 28 29 30 31 32 52 53 54 55 56 57"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="239" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="243" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="245" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 52 53 54 55 56 57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
