<!-- The mass-spring-damper of models/msd.xml driven through a first-order actuator (order n = 3).
     x1 = qpos of joint "slide" [m], x2 = qvel [m/s], x3 = the actuator's activation [N].
     Plant: m x1'' = x3 - k x1 - c x2 + d(t), tau x3' = Sat(v) - x3, m = 1 kg, k = 8 N/m,
     c = 2 N s/m, tau = 0.05 s: MuJoCo's <general dyntype="filter"> with dynprm tau, gain 1.
     Strict-feedback form (1): x1' = x2, x2' = x3 + θ1 x1 + θ2 x2, x3' = (1/tau) u + θ3 x3,
     θ = [-k/m, -c/m, -1/tau] = [-8, -2, -20] (unknown to the controller), input gain 1/tau = 20.
     The saturation |u| <= 20 N is on the command (ctrlrange): the force x3 follows it with the lag. -->
<mujoco model="msd_lag">
  <compiler angle="radian"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <!-- What the video frames: the track from the wall (x = -2) to the rail's end (x = 1.9). -->
  <statistic center="0 0 0.25" extent="2.1"/>

  <visual>
    <global offwidth="1280" offheight="720" azimuth="90" elevation="-12" fovy="25"/>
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
    <geom name="floor" type="plane" size="3 1.2 0.05" material="floor"/>
    <!-- A backdrop instead of a skybox: a textured skybox costs a third of a frame under llvmpipe. -->
    <geom name="backdrop" type="box" pos="0 5 1" size="30 0.01 8" rgba="0.86 0.89 0.93 1"/>
    <geom name="rail" type="box" pos="0 0 0.02" size="1.9 0.03 0.02" rgba="0.45 0.45 0.5 1"/>
    <geom name="wall" type="box" pos="-1.95 0 0.25" size="0.05 0.25 0.25" rgba="0.55 0.45 0.4 1"/>
    <site name="spring_anchor" pos="-1.9 0 0.15" size="0.02"/>

    <body name="mass" pos="0 0 0.15">
      <joint name="slide" type="slide" axis="1 0 0" stiffness="8" damping="2" springref="0"
             limited="false" armature="0" frictionloss="0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom name="block" type="box" size="0.1 0.1 0.1" rgba="0.2 0.45 0.8 1"/>
      <site name="spring_end" pos="-0.1 0 0" size="0.02"/>
    </body>

    <!-- Reference position y_d(t): a mocap body, moved by ppcbed each step; no physics. -->
    <body name="reference" mocap="true" pos="0 0 0.15">
      <geom name="reference_marker" type="box" size="0.005 0.16 0.16" rgba="0.9 0.2 0.15 0.45"/>
    </body>
  </worldbody>

  <tendon>
    <!-- Drawn as the spring; stiffness 0, so the joint's own stiffness is the only spring force. -->
    <spatial name="spring" width="0.015" rgba="0.85 0.7 0.2 1" stiffness="0" damping="0">
      <site site="spring_anchor"/>
      <site site="spring_end"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="motor" joint="slide" gear="1" dyntype="filter" dynprm="0.05" gaintype="fixed" gainprm="1"
             biastype="none" ctrllimited="true" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
