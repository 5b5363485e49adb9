<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tankslosh.fluid" guid="{24518b9d-b326-2ac4-ffa7-e744c17d5e64}" description="Liquid cargo in a vehicle tank: takes the tank&apos;s motion, returns the wrench of the liquid on the tank" author="tankslosh" version="0.1.0" generationTool="tankslosh fmi2 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="fluid" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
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
    <SimpleType name="Fidelity" description="Liquid model">
      <Enumeration>
        <Item name="rigid" value="1" description="Liquid frozen at its fill level (equivalent rigid body)"/>
        <Item name="ancf" value="2" description="ANCF continuum liquid (thesis Ch. 2-3): box tanks with exact walls, curved tanks with penalty contact"/>
        <Item name="ancf-ffr" value="3" description="ANCF/FFR continuum liquid (thesis Ch. 4): nodal positions and infinitesimal rotations in the tank frame, one pressure an element, held stable by node-rotation and hourglass penalties. Needs a finer mesh than ANCF: on the thesis&apos;s 112-element truck mesh a steady 0.3 g tilt is 1.4 % short but a spurious mode at 0.6 of the sloshing frequency takes a fifth of its lateral mass; on 14 x 8 x 4 (mesh.n) the sloshing mode is 2.6 % high and the tilt 0.4 % short (docs/validation.md); for comparison with the thesis, not for loads"/>
        <Item name="quasi-static" value="4" description="Free surface at every instant the plane normal to the effective gravity that holds the liquid&apos;s volume (any tank shape and fill): steady states exact, no sloshing"/>
        <Item name="pendulum" value="5" description="The quasi-static surface reached through the first lateral and longitudinal sloshing modes (potential theory for the tank and fill) as damped pendulums: an equivalent mechanical model"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="InputAxes" description="Convention of the motion inputs">
      <Enumeration>
        <Item name="world" value="1" description="tank.*: position, orientation quaternion, velocities and accelerations in the world frame (DESIGN.md&apos;s port contract); wrench.* in the world frame"/>
        <Item name="body" value="2" description="body.*: specific force, angular velocity and acceleration in tank axes, Euler angles z-y&apos;-x&apos;&apos;; body.wrench.* is the wrench in tank axes"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TankShape" description="Tank geometry">
      <Enumeration>
        <Item name="cylinder" value="1" description="Horizontal cylinder with flat ends (truck, thesis Fig. 2.3)"/>
        <Item name="ellipsoidal" value="2" description="Cylinder with half-ellipsoid heads (rail tank car, thesis Sec. 3.5.2)"/>
        <Item name="box" value="3" description="Rectangular box"/>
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
    <ScalarVariable name="fidelity" valueReference="0" description="Liquid model: rigid = frozen at the fill level (thesis Sec. 2.9); ancf = ANCF continuum (box, cylinder and ellipsoidal-head tanks); ancf-ffr = ANCF/FFR continuum (thesis Ch. 4): a reduced liquid, stiffer on coarse meshes, see docs/validation.md; quasi-static = free surface normal to the effective gravity; pendulum = that surface reached through the first sloshing modes" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Fidelity" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="tank.shape" valueReference="1" description="Tank geometry" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TankShape" start="1"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="tank.radius" valueReference="0" description="Radius of the cylindrical shell (cylinder, ellipsoidal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="0.83"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="tank.length" valueReference="1" description="Length of the cylindrical shell (cylinder, ellipsoidal), or of the box along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="5.05"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="tank.head_length" valueReference="2" description="Semi-axis along x of each half-ellipsoid head (ellipsoidal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="0.6"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="tank.width" valueReference="3" description="Box width along y (box)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="tank.height" valueReference="4" description="Box height along z (box)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="fill" valueReference="5" description="Liquid depth over tank height at rest, in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="density" valueReference="6" description="Liquid density (water: 1000)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="20000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="gravity[1]" valueReference="7" description="Gravity (world frame), x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="gravity[2]" valueReference="8" description="Gravity (world frame), y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="gravity[3]" valueReference="9" description="Gravity (world frame), z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-100.0" max="100.0" start="-9.81"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="tank.r[1]" valueReference="10" description="Position of the tank origin (world frame), x component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="tank.r[2]" valueReference="11" description="Position of the tank origin (world frame), y component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="tank.r[3]" valueReference="12" description="Position of the tank origin (world frame), z component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="tank.q[1]" valueReference="13" description="Orientation quaternion of the tank frame, w (scalar first, tank to world)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="tank.q[2]" valueReference="14" description="Orientation quaternion of the tank frame, x (scalar first, tank to world)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="tank.q[3]" valueReference="15" description="Orientation quaternion of the tank frame, y (scalar first, tank to world)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="tank.q[4]" valueReference="16" description="Orientation quaternion of the tank frame, z (scalar first, tank to world)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="tank.v[1]" valueReference="17" description="Velocity of the tank origin (world frame), x component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="tank.v[2]" valueReference="18" description="Velocity of the tank origin (world frame), y component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="tank.v[3]" valueReference="19" description="Velocity of the tank origin (world frame), z component" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="tank.w[1]" valueReference="20" description="Angular velocity of the tank (world frame), x component" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="tank.w[2]" valueReference="21" description="Angular velocity of the tank (world frame), y component" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="tank.w[3]" valueReference="22" description="Angular velocity of the tank (world frame), z component" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="tank.a[1]" valueReference="23" description="Acceleration of the tank origin (world frame), x component" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="tank.a[2]" valueReference="24" description="Acceleration of the tank origin (world frame), y component" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="tank.a[3]" valueReference="25" description="Acceleration of the tank origin (world frame), z component" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="tank.dw[1]" valueReference="26" description="Angular acceleration of the tank (world frame), x component" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="tank.dw[2]" valueReference="27" description="Angular acceleration of the tank (world frame), y component" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="tank.dw[3]" valueReference="28" description="Angular acceleration of the tank (world frame), z component" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wrench.f[1]" valueReference="29" description="Force of the liquid on the tank (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="wrench.f[2]" valueReference="30" description="Force of the liquid on the tank (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wrench.f[3]" valueReference="31" description="Force of the liquid on the tank (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wrench.t[1]" valueReference="32" description="Torque of the liquid on the tank about its origin (world frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wrench.t[2]" valueReference="33" description="Torque of the liquid on the tank about its origin (world frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wrench.t[3]" valueReference="34" description="Torque of the liquid on the tank about its origin (world frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="liquid.com[1]" valueReference="35" description="Centre of mass of the liquid (tank frame), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="liquid.com[2]" valueReference="36" description="Centre of mass of the liquid (tank frame), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="liquid.com[3]" valueReference="37" description="Centre of mass of the liquid (tank frame), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="tank.capacity" valueReference="38" description="Volume of the full tank" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="liquid.volume" valueReference="39" description="Volume of the liquid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="liquid.mass" valueReference="40" description="Mass of the liquid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="liquid.inertia[1,1]" valueReference="41" description="Inertia tensor of the liquid about its centre of mass (tank axes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="liquid.inertia[2,2]" valueReference="42" description="Inertia tensor of the liquid about its centre of mass (tank axes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="liquid.inertia[3,3]" valueReference="43" description="Inertia tensor of the liquid about its centre of mass (tank axes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="liquid.inertia[1,2]" valueReference="44" description="Inertia tensor of the liquid about its centre of mass (tank axes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="liquid.inertia[1,3]" valueReference="45" description="Inertia tensor of the liquid about its centre of mass (tank axes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="liquid.inertia[2,3]" valueReference="46" description="Inertia tensor of the liquid about its centre of mass (tank axes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="mesh.n[1]" valueReference="2" description="ancf: elements of the liquid along x, y, z; 0: the default, the thesis&apos;s truck mesh for a round tank (6 x 4 x 2, with ancf-ffr 14 x 4 x 2), 4 x 1 x 2 for a box, x component" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="64" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="mesh.n[2]" valueReference="3" description="ancf: elements of the liquid along x, y, z; 0: the default, the thesis&apos;s truck mesh for a round tank (6 x 4 x 2, with ancf-ffr 14 x 4 x 2), 4 x 1 x 2 for a box, y component" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="64" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="mesh.n[3]" valueReference="4" description="ancf: elements of the liquid along x, y, z; 0: the default, the thesis&apos;s truck mesh for a round tank (6 x 4 x 2, with ancf-ffr 14 x 4 x 2), 4 x 1 x 2 for a box, z component" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="64" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="liquid.modes" valueReference="5" description="ancf: modes of the modal reduction about the settled state (0: the full liquid); the lowest ones, near-zero circulation modes first" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="solver.step" valueReference="47" description="ancf: nominal internal step of the generalized-alpha integrator (halved on Newton failure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.002"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="liquid.bulk_modulus" valueReference="48" description="ancf: incompressibility penalty k of U = k/2 int (J - 1)^2 dV0 (thesis Eq. 2.4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="100000000.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="liquid.rotation_penalty" valueReference="49" description="ancf-ffr: irrotationality penalty k_r of k_r/2 int |skew F|^2 dV0, a study (it resists the liquid&apos;s turn in a round tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="liquid.node_rotation_penalty" valueReference="50" description="ancf-ffr: holds each node&apos;s gradient rotation to its elements&apos; (with one pressure an element, the hydrostatic prestress makes the nodes&apos; own turns unstable without it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="liquid.hourglass_penalty" valueReference="51" description="ancf-ffr: hourglass penalty on the node positions (the prestress makes hourglass modes unstable without it; larger values stiffen the sloshing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="liquid.barrier_penalty" valueReference="52" description="ancf-ffr: one-sided pointwise penalty on det J below 0.5 (one pressure an element keeps each element&apos;s volume, not each point&apos;s; this stops violent runs folding elements inside)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="liquid.viscosity" valueReference="53" description="ancf: dynamic viscosity of the Navier-Stokes stress (water: 1e-3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="contact.stiffness" valueReference="54" description="ancf, curved tanks: penalty stiffness K of the wall traction K d^1.5, in Pa/m^1.5 (0.4 mm under the half-full truck tank&apos;s 8 kPa)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1000000000.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="contact.friction" valueReference="55" description="ancf, curved tanks: Coulomb friction coefficient between liquid and wall; 0: water slides, held back by the wall&apos;s viscous layer alone (0.5 reproduces the thesis, Sec. 3.3.1, and holds a tilted surface at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="solver.tolerance" valueReference="56" description="ancf: Newton tolerance of each internal step, relative to the liquid&apos;s coordinates (positions in m, gradients), with the same value as the absolute part in m for coordinates near zero" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="solver.reuse_jacobian" valueReference="0" description="ancf: keep the Newton matrix across communication points (about 1.5 times faster in fmpy alone); a restored FMU state then replays to the Newton tolerance, not bit for bit, so leave it off under a master that rolls back" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="liquid.volume_error" valueReference="57" description="Relative volume error v/V0 - 1 of the liquid (0 for rigid)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="liquid.min_det_j" valueReference="58" description="Smallest element Jacobian determinant det J at the penalty points (1 for rigid)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="liquid.kinetic_energy" valueReference="59" description="Kinetic energy of the liquid relative to the tank frame (0 for rigid)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="solver.steps" valueReference="6" description="ancf: internal sub-steps taken" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="solver.rejections" valueReference="7" description="ancf: internal sub-steps rejected and retried at half the size" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="solver.newton_iterations" valueReference="8" description="ancf: Newton iterations" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="solver.factorizations" valueReference="9" description="ancf: Jacobian evaluations and sparse LU factorizations" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="input.axes" valueReference="10" description="Which inputs give the tank&apos;s motion: world = tank.* (pose, velocities and accelerations in the world frame); body = body.* (accelerometer specific force, rates, their derivatives and Euler angles, tank axes)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputAxes" start="1"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="body.f[1]" valueReference="60" description="input.axes = body: specific force f = A^T (a - g), what an accelerometer on the tank reads (tank axes; level at rest: 0, 0, 9.81), x component" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="body.f[2]" valueReference="61" description="input.axes = body: specific force f = A^T (a - g), what an accelerometer on the tank reads (tank axes; level at rest: 0, 0, 9.81), y component" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="body.f[3]" valueReference="62" description="input.axes = body: specific force f = A^T (a - g), what an accelerometer on the tank reads (tank axes; level at rest: 0, 0, 9.81), z component" causality="input" variability="continuous">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="body.w[1]" valueReference="63" description="input.axes = body: angular velocity (tank axes: roll, pitch, yaw rate), x component" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="body.w[2]" valueReference="64" description="input.axes = body: angular velocity (tank axes: roll, pitch, yaw rate), y component" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="body.w[3]" valueReference="65" description="input.axes = body: angular velocity (tank axes: roll, pitch, yaw rate), z component" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="body.dw[1]" valueReference="66" description="input.axes = body: angular acceleration (tank axes), x component" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="body.dw[2]" valueReference="67" description="input.axes = body: angular acceleration (tank axes), y component" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="body.dw[3]" valueReference="68" description="input.axes = body: angular acceleration (tank axes), z component" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="body.euler[1]" valueReference="69" description="input.axes = body: Euler angles of the tank, ISO 8855 z-y&apos;-x&apos;&apos; (1 roll about x, 2 pitch about y, 3 yaw about z; A = Rz(yaw) Ry(pitch) Rx(roll)), x component" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="body.euler[2]" valueReference="70" description="input.axes = body: Euler angles of the tank, ISO 8855 z-y&apos;-x&apos;&apos; (1 roll about x, 2 pitch about y, 3 yaw about z; A = Rz(yaw) Ry(pitch) Rx(roll)), y component" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="body.euler[3]" valueReference="71" description="input.axes = body: Euler angles of the tank, ISO 8855 z-y&apos;-x&apos;&apos; (1 roll about x, 2 pitch about y, 3 yaw about z; A = Rz(yaw) Ry(pitch) Rx(roll)), z component" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="body.wrench.f[1]" valueReference="72" description="Force of the liquid on the tank (tank axes), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="body.wrench.f[2]" valueReference="73" description="Force of the liquid on the tank (tank axes), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="body.wrench.f[3]" valueReference="74" description="Force of the liquid on the tank (tank axes), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="body.wrench.t[1]" valueReference="75" description="Torque of the liquid on the tank about its origin (tank axes), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="body.wrench.t[2]" valueReference="76" description="Torque of the liquid on the tank about its origin (tank axes), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="body.wrench.t[3]" valueReference="77" description="Torque of the liquid on the tank about its origin (tank axes), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="solver.max_substeps" valueReference="11" description="ancf: most internal sub-step attempts (accepted and rejected) in one communication step; past it fmi2DoStep returns fmi2Discard with the reason" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="200"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="solver.max_step_time" valueReference="78" description="ancf: most wall-clock time of one communication step (0: no limit); past it fmi2DoStep returns fmi2Discard with the reason. Off by default: a limit makes the result depend on the machine&apos;s speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="contact.layer_frequency" valueReference="79" description="ancf: frequency the wall&apos;s viscous (Stokes) boundary layer is tuned to, a wall shear rho sqrt(nu omega / 2) per unit slip velocity; 0: the geometric mean of the tank&apos;s first lateral and longitudinal sloshing frequencies (potential theory)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="pendulum.damping" valueReference="80" description="pendulum: damping ratio of both sloshing modes; 0: the wall&apos;s Stokes layer for liquid.viscosity, each mode at its own frequency (about 2.4e-4 for water half-filling the truck&apos;s tank)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="impulse.f[1]" valueReference="81" description="Force of the liquid on the tank at zero tank acceleration, W0 = W + B M B^T (a, dw) (world frame; impulsive-mass port), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="impulse.f[2]" valueReference="82" description="Force of the liquid on the tank at zero tank acceleration, W0 = W + B M B^T (a, dw) (world frame; impulsive-mass port), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="impulse.f[3]" valueReference="83" description="Force of the liquid on the tank at zero tank acceleration, W0 = W + B M B^T (a, dw) (world frame; impulsive-mass port), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="impulse.t[1]" valueReference="84" description="Torque of the liquid about the tank origin at zero tank acceleration, W0 (world frame; impulsive-mass port), x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="impulse.t[2]" valueReference="85" description="Torque of the liquid about the tank origin at zero tank acceleration, W0 (world frame; impulsive-mass port), y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="impulse.t[3]" valueReference="86" description="Torque of the liquid about the tank origin at zero tank acceleration, W0 (world frame; impulsive-mass port), z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="impulse.mass[1]" valueReference="87" description="Impulsive mass of the liquid, -df1/da1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="impulse.mass[2]" valueReference="88" description="Impulsive mass of the liquid, -df1/da2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="impulse.mass[3]" valueReference="89" description="Impulsive mass of the liquid, -df1/da3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="impulse.mass[4]" valueReference="90" description="Impulsive mass of the liquid, -df1/ddw1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="impulse.mass[5]" valueReference="91" description="Impulsive mass of the liquid, -df1/ddw2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="impulse.mass[6]" valueReference="92" description="Impulsive mass of the liquid, -df1/ddw3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="impulse.mass[7]" valueReference="93" description="Impulsive mass of the liquid, -df2/da1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="impulse.mass[8]" valueReference="94" description="Impulsive mass of the liquid, -df2/da2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="impulse.mass[9]" valueReference="95" description="Impulsive mass of the liquid, -df2/da3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="impulse.mass[10]" valueReference="96" description="Impulsive mass of the liquid, -df2/ddw1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="impulse.mass[11]" valueReference="97" description="Impulsive mass of the liquid, -df2/ddw2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="impulse.mass[12]" valueReference="98" description="Impulsive mass of the liquid, -df2/ddw3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="impulse.mass[13]" valueReference="99" description="Impulsive mass of the liquid, -df3/da1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="impulse.mass[14]" valueReference="100" description="Impulsive mass of the liquid, -df3/da2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="impulse.mass[15]" valueReference="101" description="Impulsive mass of the liquid, -df3/da3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="impulse.mass[16]" valueReference="102" description="Impulsive mass of the liquid, -df3/ddw1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="impulse.mass[17]" valueReference="103" description="Impulsive mass of the liquid, -df3/ddw2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="impulse.mass[18]" valueReference="104" description="Impulsive mass of the liquid, -df3/ddw3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="impulse.mass[19]" valueReference="105" description="Impulsive mass of the liquid, -dt1/da1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="impulse.mass[20]" valueReference="106" description="Impulsive mass of the liquid, -dt1/da2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="impulse.mass[21]" valueReference="107" description="Impulsive mass of the liquid, -dt1/da3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="impulse.mass[22]" valueReference="108" description="Impulsive mass of the liquid, -dt1/ddw1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="impulse.mass[23]" valueReference="109" description="Impulsive mass of the liquid, -dt1/ddw2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="impulse.mass[24]" valueReference="110" description="Impulsive mass of the liquid, -dt1/ddw3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="impulse.mass[25]" valueReference="111" description="Impulsive mass of the liquid, -dt2/da1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="impulse.mass[26]" valueReference="112" description="Impulsive mass of the liquid, -dt2/da2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="impulse.mass[27]" valueReference="113" description="Impulsive mass of the liquid, -dt2/da3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="impulse.mass[28]" valueReference="114" description="Impulsive mass of the liquid, -dt2/ddw1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="impulse.mass[29]" valueReference="115" description="Impulsive mass of the liquid, -dt2/ddw2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="impulse.mass[30]" valueReference="116" description="Impulsive mass of the liquid, -dt2/ddw3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="impulse.mass[31]" valueReference="117" description="Impulsive mass of the liquid, -dt3/da1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="impulse.mass[32]" valueReference="118" description="Impulsive mass of the liquid, -dt3/da2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="impulse.mass[33]" valueReference="119" description="Impulsive mass of the liquid, -dt3/da3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="impulse.mass[34]" valueReference="120" description="Impulsive mass of the liquid, -dt3/ddw1 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="impulse.mass[35]" valueReference="121" description="Impulsive mass of the liquid, -dt3/ddw2 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="impulse.mass[36]" valueReference="122" description="Impulsive mass of the liquid, -dt3/ddw3 (tank axes, about the tank origin; row-major 6 x 6); 0 for ancf, ancf-ffr and modal" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2" nominal="10000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="33" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="34" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="35" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="36" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="37" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="85" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="86" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="87" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="88" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="89" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="90" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="95" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="96" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="97" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="98" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="99" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="100" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="101" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="102" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="103" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="104" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="105" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="106" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="107" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="108" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="109" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="110" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="111" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="112" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="113" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="114" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="115" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="116" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="117" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="118" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="119" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="120" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="121" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="122" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="123" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="124" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="125" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="126" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="127" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="128" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="129" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="130" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="131" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="132" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="133" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="134" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="135" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
      <Unknown index="136" dependencies="16 17 18 19 23 24 25 26 27 28 29 30 31 73 74 75 76 77 78 79 80 81 82 83 84"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 91 92 93 94"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 16 17 18 19 23 24 25 26 27 28 29 30 31 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 72 73 74 75 76 77 78 79 80 81 82 83 84 91 92 93 94"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
