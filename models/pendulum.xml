<!-- Pendulum with a saturated torque motor: the situation the self-adjusting funnel is for.
     x1 = qpos of hinge "hinge" [rad] (0 = hanging down), x2 = qvel [rad/s].
     Plant: I x1'' = Sat(v) - m g l sin(x1) - b x2, with
       m = 1.96 kg at l = 0.5 m below the axis, inertia about its centre 0.01 kg m^2,
       so I = 0.01 + m l^2 = 0.5 kg m^2 and m g l = 9.6138 N m; hinge damping b = 0.1 N m s.
     Strict-feedback form (1): x1' = x2, x2' = (1/I) u + θᵀ[sin x1, x2], θ = [-mgl/I, -b/I]
       = [-19.2276, -0.2] (unknown to the controller), input gain 1/I = 2 (known).
     The motor's |u| <= 6 N m is below m g l: no input holds the arm beyond
     asin(6/9.6138) = 0.674 rad (38.6°) from the bottom, and none holds it horizontal. -->
<mujoco model="pendulum">
  <compiler angle="radian"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <!-- What the video frames: the arm's whole circle about the pivot at 1.2 m. A video's wide
       scene strip shows a quarter extent above and below the centre: ±0.65 m. -->
  <statistic center="0 0 1.2" extent="2.6"/>

  <visual>
    <global offwidth="1280" offheight="720" azimuth="90" elevation="0" fovy="35"/>
    <quality offsamples="0" shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.72 0.74 0.77"
             width="256" height="256"/>
    <material name="floor" texture="grid" texrepeat="2 2" texuniform="true"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0"/>
  </default>

  <worldbody>
    <light pos="0 -2 3" dir="0 0.6 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 1.2 0.05" material="floor"/>
    <geom name="backdrop" type="box" pos="0 5 1" size="30 0.01 8" rgba="0.86 0.89 0.93 1"/>
    <geom name="post" type="box" pos="0 0.08 0.6" size="0.03 0.03 0.6" rgba="0.45 0.45 0.5 1"/>

    <body name="arm" pos="0 0 1.2">
      <joint name="hinge" type="hinge" axis="0 1 0" damping="0.1" limited="false" armature="0" frictionloss="0"/>
      <inertial pos="0 0 -0.5" mass="1.96" diaginertia="0.01 0.01 0.01"/>
      <geom name="rod" type="capsule" fromto="0 0 0 0 0 -0.5" size="0.015" rgba="0.3 0.3 0.35 1"/>
      <geom name="bob" type="sphere" pos="0 0 -0.5" size="0.06" rgba="0.2 0.45 0.8 1"/>
    </body>

    <!-- Reference angle y_d(t): a mocap body at the pivot, turned to y_d about the hinge axis
         by ppcbed each step; no physics. -->
    <body name="reference" mocap="true" pos="0 -0.02 1.2">
      <geom name="reference_marker" type="capsule" fromto="0 0 -0.3 0 0 -0.58" size="0.008"
            rgba="0.9 0.2 0.15 0.6"/>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor" joint="hinge" gear="1" ctrllimited="true" ctrlrange="-6 6"/>
  </actuator>
</mujoco>
