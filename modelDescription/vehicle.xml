<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tankslosh.vehicle" guid="{643e66cc-2f59-52f0-7e85-89f909a1eb9d}" description="Vehicle carrying a liquid tank: takes the wrench of the liquid on the tank, returns the tank&apos;s motion" author="tankslosh" version="0.1.0" generationTool="tankslosh fmi2 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="vehicle" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Vehicle" description="Vehicle model">
      <Enumeration>
        <Item name="spring_tank" value="1" description="Rigid tank translating in x and y on springs and dampers to ground, forced laterally (added-mass test)"/>
        <Item name="truck" value="2" description="The thesis&apos;s medium-duty tanker truck: 18 rigid bodies, Ackermann steering, brush tires, driven along a maneuver"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Maneuver" description="What drives the truck">
      <Enumeration>
        <Item name="straight" value="1" description="Straight road at constant speed"/>
        <Item name="braking" value="2" description="Straight road, braking from maneuver.speed to braking.speed"/>
        <Item name="lane_change" value="3" description="Lane change by lane_change.offset in lane_change.duration"/>
        <Item name="curve" value="4" description="Constant-radius curve entered through a clothoid"/>
        <Item name="tilt_table" value="5" description="Parked on a platform tilted at tilt.rate, left side up, until the left wheels lift off: the static roll threshold"/>
        <Item name="ramp_steer" value="6" description="Left turn at maneuver.speed, the lateral acceleration rising to 1 g in ramp_steer.duration, until the inner wheels lift off: the steady-state roll threshold"/>
        <Item name="double_lane_change" value="7" description="ISO 3888-1 double lane change at maneuver.speed: 15 m entry, 30 m change, 25 m side lane 3.5 m to the left, 25 m back, 15 m exit; stops if one side&apos;s wheels lift off"/>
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
    <ScalarVariable name="vehicle" valueReference="0" description="Vehicle model: truck = the thesis&apos;s tanker truck (the default); spring_tank = a tank on springs to ground, forced laterally (the added-mass test rig)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Vehicle" start="2"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="tank.mass" valueReference="0" description="Mass of the empty tank body, m_s (spring_tank; thesis Table 2.1: 1301 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000000.0" start="1301.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="spring.stiffness[1]" valueReference="1" description="Stiffness of the spring to ground along x (longitudinal), k (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="spring.stiffness[2]" valueReference="2" description="Stiffness of the spring to ground along y (lateral), k (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="spring.damping[1]" valueReference="3" description="Rate of the damper to ground along x (longitudinal), c (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="spring.damping[2]" valueReference="4" description="Rate of the damper to ground along y (lateral), c (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="forcing.amplitude" valueReference="5" description="Amplitude F0 of the lateral force F0 sin(2 pi f (t - t_start)) on the tank (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-100000000.0" max="100000000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="forcing.frequency" valueReference="6" description="Frequency f of the lateral forcing (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="tank.x0" valueReference="7" description="Initial x of the tank origin (springs relaxed at 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="tank.y0" valueReference="8" description="Initial y of the tank origin (springs relaxed at 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="tank.z0" valueReference="9" description="Height of the tank origin, fixed (spring_tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="tank.vx0" valueReference="10" description="Initial x velocity of the tank origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="tank.vy0" valueReference="11" description="Initial y velocity of the tank origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="solver.step" valueReference="12" description="Internal step of the implicit generalized-alpha integrator (at most; communication steps are met exactly)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="solver.rho_inf" valueReference="13" description="Spectral radius at infinity of generalized-alpha: 1 = trapezoidal rule, no numerical damping" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="maneuver" valueReference="1" description="What drives the truck (the front axle centre follows the road at the speed profile, the steering the road&apos;s curvature)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Maneuver" start="3"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="maneuver.speed" valueReference="14" description="Initial speed of the truck for the straight, braking and lane-change maneuvers (thesis Table 2.3: 55 mph)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="24.5872"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="maneuver.start" valueReference="15" description="Time after the first step at which the lane change, the braking or the curve begins (straight driving before)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="lane_change.offset" valueReference="16" description="Lateral offset of the lane change, positive to the left (thesis: 3.7 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="3.7"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="lane_change.duration" valueReference="17" description="Duration of the lane change at the initial speed (thesis: 4 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="braking.speed" valueReference="18" description="Speed at the end of the braking (thesis: 20 mph = 8.9408 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="8.9408"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="braking.duration" valueReference="19" description="Duration of the braking; the deceleration is (V0 - V1) pi/(2T) sin(pi t/T)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="curve.radius" valueReference="20" description="Radius of the curve, positive for a left-hand curve, negative for a right-hand one (thesis: 150 ft = 45.72 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000.0" max="100000.0" start="45.72"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="curve.speed" valueReference="21" description="Speed of the truck through the curve (thesis Table 2.3: 25 mph)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="11.176"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="curve.spiral" valueReference="22" description="Length of the clothoid that leads into the curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="tilt.rate" valueReference="23" description="Tilt rate of the tilt table (maneuver = tilt_table): the left side rises from maneuver.start until every left wheel has lifted off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="1.0" start="0.008726646259971648"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="ramp_steer.duration" valueReference="24" description="Time the lateral acceleration V^2 kappa of the ramp steer (maneuver = ramp_steer, a left turn at maneuver.speed) takes to rise from 0 to 1 g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="20.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="double_lane_change.width" valueReference="25" description="Vehicle width that sets the cone lanes of the ISO 3888-1 double lane change (maneuver = double_lane_change, at maneuver.speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="2.44"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="payload.mass" valueReference="26" description="Rigid payload welded to the tank at its origin (thesis Table 2.1, rigid fluid: 5464 kg); 0 when a liquid FMU is coupled" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="5464.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="payload.inertia[1]" valueReference="27" description="Principal moment of inertia of the payload about its centre of mass, x axis (Table 2.1 rigid fluid: 1204, 11877, 12555 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="10000000.0" start="1204.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="payload.inertia[2]" valueReference="28" description="Principal moment of inertia of the payload about its centre of mass, y axis (Table 2.1 rigid fluid: 1204, 11877, 12555 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="10000000.0" start="11877.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="payload.inertia[3]" valueReference="29" description="Principal moment of inertia of the payload about its centre of mass, z axis (Table 2.1 rigid fluid: 1204, 11877, 12555 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="10000000.0" start="12555.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="payload.offset[1]" valueReference="30" description="Centre of mass of the payload from the tank origin, tank frame, x (default: the half-full truck tank&apos;s liquid centroid, 4R/(3 pi) = 0.352 m below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="payload.offset[2]" valueReference="31" description="Centre of mass of the payload from the tank origin, tank frame, y (default: the half-full truck tank&apos;s liquid centroid, 4R/(3 pi) = 0.352 m below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="payload.offset[3]" valueReference="32" description="Centre of mass of the payload from the tank origin, tank frame, z (default: the half-full truck tank&apos;s liquid centroid, 4R/(3 pi) = 0.352 m below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="-0.3522629407100617"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="tank.position[1]" valueReference="33" description="Tank origin in the truck&apos;s reference pose, x (forward): from the ground below the front axle centre (truck)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-20.0" max="20.0" start="-4.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="tank.position[2]" valueReference="34" description="Tank origin in the truck&apos;s reference pose, y (left): from the ground below the front axle centre (truck)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-20.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="tank.position[3]" valueReference="35" description="Tank origin in the truck&apos;s reference pose, z (up): from the ground below the front axle centre (truck)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-20.0" max="20.0" start="2.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wrench.f[1]" valueReference="36" description="Force of the liquid on the tank (world frame), x component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wrench.f[2]" valueReference="37" description="Force of the liquid on the tank (world frame), y component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wrench.f[3]" valueReference="38" description="Force of the liquid on the tank (world frame), z component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="wrench.t[1]" valueReference="39" description="Torque of the liquid on the tank about its origin (no effect on spring_tank) (world frame), x component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wrench.t[2]" valueReference="40" description="Torque of the liquid on the tank about its origin (no effect on spring_tank) (world frame), y component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wrench.t[3]" valueReference="41" description="Torque of the liquid on the tank about its origin (no effect on spring_tank) (world frame), z component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="tank.r[1]" valueReference="42" description="Position of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="tank.r[2]" valueReference="43" description="Position of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="tank.r[3]" valueReference="44" description="Position of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="tank.q[1]" valueReference="45" description="Orientation quaternion of the tank frame, w (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="tank.q[2]" valueReference="46" description="Orientation quaternion of the tank frame, x (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="tank.q[3]" valueReference="47" description="Orientation quaternion of the tank frame, y (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="tank.q[4]" valueReference="48" description="Orientation quaternion of the tank frame, z (scalar first, tank to world)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="tank.v[1]" valueReference="49" description="Velocity of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="tank.v[2]" valueReference="50" description="Velocity of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="tank.v[3]" valueReference="51" description="Velocity of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="tank.w[1]" valueReference="52" description="Angular velocity of the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="tank.w[2]" valueReference="53" description="Angular velocity of the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="tank.w[3]" valueReference="54" description="Angular velocity of the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="tank.a[1]" valueReference="55" description="Acceleration of the tank origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="tank.a[2]" valueReference="56" description="Acceleration of the tank origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="tank.a[3]" valueReference="57" description="Acceleration of the tank origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="tank.dw[1]" valueReference="58" description="Angular acceleration of the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="tank.dw[2]" valueReference="59" description="Angular acceleration of the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="tank.dw[3]" valueReference="60" description="Angular acceleration of the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="spring.force[1]" valueReference="61" description="Force of the spring on the tank, -k r, x component (dampers not included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="spring.force[2]" valueReference="62" description="Force of the spring on the tank, -k r, y component (dampers not included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="vehicle.energy" valueReference="63" description="Kinetic energy plus the energy stored in the springs (truck: and the potential energy of gravity, zero at ground level)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="tire.normal[1]" valueReference="64" description="Normal force F_z of the ground on tire 1 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="tire.normal[2]" valueReference="65" description="Normal force F_z of the ground on tire 2 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="tire.normal[3]" valueReference="66" description="Normal force F_z of the ground on tire 3 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="tire.normal[4]" valueReference="67" description="Normal force F_z of the ground on tire 4 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="tire.normal[5]" valueReference="68" description="Normal force F_z of the ground on tire 5 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="tire.normal[6]" valueReference="69" description="Normal force F_z of the ground on tire 6 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="tire.normal[7]" valueReference="70" description="Normal force F_z of the ground on tire 7 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="tire.normal[8]" valueReference="71" description="Normal force F_z of the ground on tire 8 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="tire.normal[9]" valueReference="72" description="Normal force F_z of the ground on tire 9 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="tire.normal[10]" valueReference="73" description="Normal force F_z of the ground on tire 10 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="tire.lateral[1]" valueReference="74" description="Lateral force F_y of the ground on tire 1 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="tire.lateral[2]" valueReference="75" description="Lateral force F_y of the ground on tire 2 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="tire.lateral[3]" valueReference="76" description="Lateral force F_y of the ground on tire 3 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="tire.lateral[4]" valueReference="77" description="Lateral force F_y of the ground on tire 4 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="tire.lateral[5]" valueReference="78" description="Lateral force F_y of the ground on tire 5 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="tire.lateral[6]" valueReference="79" description="Lateral force F_y of the ground on tire 6 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="tire.lateral[7]" valueReference="80" description="Lateral force F_y of the ground on tire 7 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="tire.lateral[8]" valueReference="81" description="Lateral force F_y of the ground on tire 8 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="tire.lateral[9]" valueReference="82" description="Lateral force F_y of the ground on tire 9 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="tire.lateral[10]" valueReference="83" description="Lateral force F_y of the ground on tire 10 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="tire.longitudinal[1]" valueReference="84" description="Longitudinal force F_x of the ground on tire 1 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="tire.longitudinal[2]" valueReference="85" description="Longitudinal force F_x of the ground on tire 2 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="tire.longitudinal[3]" valueReference="86" description="Longitudinal force F_x of the ground on tire 3 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="tire.longitudinal[4]" valueReference="87" description="Longitudinal force F_x of the ground on tire 4 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="tire.longitudinal[5]" valueReference="88" description="Longitudinal force F_x of the ground on tire 5 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="tire.longitudinal[6]" valueReference="89" description="Longitudinal force F_x of the ground on tire 6 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="tire.longitudinal[7]" valueReference="90" description="Longitudinal force F_x of the ground on tire 7 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="tire.longitudinal[8]" valueReference="91" description="Longitudinal force F_x of the ground on tire 8 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="tire.longitudinal[9]" valueReference="92" description="Longitudinal force F_x of the ground on tire 9 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="tire.longitudinal[10]" valueReference="93" description="Longitudinal force F_x of the ground on tire 10 (contact frame: x along the wheel&apos;s heading, y to its left; tire numbers in the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="vehicle.speed" valueReference="94" description="Forward speed of the sprung mass (velocity along its x axis)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="path.error" valueReference="95" description="Horizontal distance of the driven front axle centre from its target on the road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="steering.angle[1]" valueReference="96" description="Steering angle of the left front wheel relative to the axle, left turns positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="steering.angle[2]" valueReference="97" description="Steering angle of the right front wheel relative to the axle, left turns positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="rollover.ltr" valueReference="98" description="Load transfer ratio |sum F_z left - sum F_z right| / sum F_z of the tire normal forces (1: one side lifted off)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="rollover.lateral" valueReference="99" description="Lateral acceleration of the truck in g: tan of the tilt angle on the tilt table, else the sprung mass&apos;s horizontal acceleration to the left of its heading" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="rollover.wheels_lifted" valueReference="100" description="Number of tires with no normal force" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="rollover.lift_off" valueReference="101" description="1 once every wheel of one side has lifted off (the run then stops), else 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="rollover.time" valueReference="102" description="Time of the lift-off (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="rollover.threshold" valueReference="103" description="rollover.lateral at the lift-off, in g: the static roll threshold on the tilt table, the steady-state one in the ramp steer (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="platform.angle" valueReference="104" description="Tilt angle of the tilt table, left side up (0 for the other maneuvers)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="impulse.f[1]" valueReference="105" description="Force of the liquid on the tank at zero tank acceleration, W0 (impulsive-mass port; add to wrench.f, do not connect both) (world frame), x component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="impulse.f[2]" valueReference="106" description="Force of the liquid on the tank at zero tank acceleration, W0 (impulsive-mass port; add to wrench.f, do not connect both) (world frame), y component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="impulse.f[3]" valueReference="107" description="Force of the liquid on the tank at zero tank acceleration, W0 (impulsive-mass port; add to wrench.f, do not connect both) (world frame), z component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="impulse.t[1]" valueReference="108" description="Torque of the liquid about the tank origin at zero tank acceleration, W0 (impulsive-mass port) (world frame), x component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="impulse.t[2]" valueReference="109" description="Torque of the liquid about the tank origin at zero tank acceleration, W0 (impulsive-mass port) (world frame), y component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="impulse.t[3]" valueReference="110" description="Torque of the liquid about the tank origin at zero tank acceleration, W0 (impulsive-mass port) (world frame), z component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="impulse.mass[1]" valueReference="111" description="Impulsive mass of the liquid, -df1/da1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="impulse.mass[2]" valueReference="112" description="Impulsive mass of the liquid, -df1/da2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="impulse.mass[3]" valueReference="113" description="Impulsive mass of the liquid, -df1/da3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="impulse.mass[4]" valueReference="114" description="Impulsive mass of the liquid, -df1/ddw1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="impulse.mass[5]" valueReference="115" description="Impulsive mass of the liquid, -df1/ddw2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="impulse.mass[6]" valueReference="116" description="Impulsive mass of the liquid, -df1/ddw3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="impulse.mass[7]" valueReference="117" description="Impulsive mass of the liquid, -df2/da1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="impulse.mass[8]" valueReference="118" description="Impulsive mass of the liquid, -df2/da2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="impulse.mass[9]" valueReference="119" description="Impulsive mass of the liquid, -df2/da3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="impulse.mass[10]" valueReference="120" description="Impulsive mass of the liquid, -df2/ddw1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="impulse.mass[11]" valueReference="121" description="Impulsive mass of the liquid, -df2/ddw2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="impulse.mass[12]" valueReference="122" description="Impulsive mass of the liquid, -df2/ddw3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="impulse.mass[13]" valueReference="123" description="Impulsive mass of the liquid, -df3/da1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="impulse.mass[14]" valueReference="124" description="Impulsive mass of the liquid, -df3/da2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="impulse.mass[15]" valueReference="125" description="Impulsive mass of the liquid, -df3/da3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="impulse.mass[16]" valueReference="126" description="Impulsive mass of the liquid, -df3/ddw1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="impulse.mass[17]" valueReference="127" description="Impulsive mass of the liquid, -df3/ddw2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="impulse.mass[18]" valueReference="128" description="Impulsive mass of the liquid, -df3/ddw3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="impulse.mass[19]" valueReference="129" description="Impulsive mass of the liquid, -dt1/da1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="impulse.mass[20]" valueReference="130" description="Impulsive mass of the liquid, -dt1/da2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="impulse.mass[21]" valueReference="131" description="Impulsive mass of the liquid, -dt1/da3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="impulse.mass[22]" valueReference="132" description="Impulsive mass of the liquid, -dt1/ddw1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="impulse.mass[23]" valueReference="133" description="Impulsive mass of the liquid, -dt1/ddw2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="impulse.mass[24]" valueReference="134" description="Impulsive mass of the liquid, -dt1/ddw3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="impulse.mass[25]" valueReference="135" description="Impulsive mass of the liquid, -dt2/da1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="impulse.mass[26]" valueReference="136" description="Impulsive mass of the liquid, -dt2/da2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="impulse.mass[27]" valueReference="137" description="Impulsive mass of the liquid, -dt2/da3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="impulse.mass[28]" valueReference="138" description="Impulsive mass of the liquid, -dt2/ddw1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="impulse.mass[29]" valueReference="139" description="Impulsive mass of the liquid, -dt2/ddw2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="impulse.mass[30]" valueReference="140" description="Impulsive mass of the liquid, -dt2/ddw3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="impulse.mass[31]" valueReference="141" description="Impulsive mass of the liquid, -dt3/da1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="impulse.mass[32]" valueReference="142" description="Impulsive mass of the liquid, -dt3/da2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="impulse.mass[33]" valueReference="143" description="Impulsive mass of the liquid, -dt3/da3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="impulse.mass[34]" valueReference="144" description="Impulsive mass of the liquid, -dt3/ddw1 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="impulse.mass[35]" valueReference="145" description="Impulsive mass of the liquid, -dt3/ddw2 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="impulse.mass[36]" valueReference="146" description="Impulsive mass of the liquid, -dt3/ddw3 (tank axes, about the tank origin; row-major 6 x 6): carried on the tank body (truck)" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies="39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="59" dependencies="39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="60" dependencies="39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="61" dependencies="39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="62" dependencies="39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="63" dependencies="39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
