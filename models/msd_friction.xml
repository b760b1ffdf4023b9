<!-- The mass-spring-damper of models/msd.xml with physics the controllers' model lacks:
     Coulomb friction (frictionloss 2 N: the joint sticks while |net force| < 2 N) and a hard
     end stop at x1 = -0.7 m (joint range, a limit constraint; the reference reaches -0.6 m).
     x1 = qpos of joint "slide" [m], x2 = qvel [m/s]; m = 1 kg, k = 8 N/m, c = 2 N s/m, |u| <= 20 N.
     Neither term is of the form θᵀφ(x) with a smooth φ: the controllers see the MSD of (1) and
     the reference engine has no twin of this plant (docs: README, "The models").
     MuJoCo makes both soft constraints; their time constant 4 ms (default 20 ms, at least two
     1 ms steps) keeps the block within 2.3 mm of the stop at full force (measured). -->
<mujoco model="msd_friction">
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
             limited="true" range="-0.7 1.9" armature="0" frictionloss="2"
             solreflimit="0.004 1" solreffriction="0.004 1"/>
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
    <motor name="motor" joint="slide" gear="1" ctrllimited="true" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
