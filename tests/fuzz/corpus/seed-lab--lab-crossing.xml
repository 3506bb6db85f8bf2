<?xml version="1.0"?>
<!-- The seed paper's driving test (its section 4): the 45.24 kg lab vehicle crosses the lab
     plate on the middle lane at 1.0 m/s, arriving at constant speed on a rigid approach. -->
<trestle version="1" title="Seed lab crossing: 45.24 kg vehicle at 1.0 m/s, middle lane">
  <model dimension="3">
    <include file="lab-plate-model.xml"/>
    <include file="../vehicles/seed-lab-vehicle.xml"/>
    <!-- The lab floor and the plate are smooth; studies/roughness.xml makes this road rough. -->
    <road id="floor" type="smooth"/>
    <!-- The centre of mass starts 0.5 m before the plate, so all four wheels are on the approach. -->
    <vehicle id="car" type="seed-lab-vehicle" grillage="plate" offset="0" speed="1.0" start="-0.5" road="floor">
      <!-- The paper puts accelerometers at the vehicle's four corners (its section 3.1) but gives
           no coordinates: two opposite corners of the assumed 0.6 m x 0.4 m body
           (../vehicles/README.md) stand for them. "body", at the centre of mass, is the channel
           compared with the paper's one vehicle acceleration (Table 4), also an assumption. -->
      <sensor name="body" x="0" y="0"/>
      <sensor name="front_left" x="0.3" y="0.2"/>
      <sensor name="rear_right" x="-0.3" y="-0.2"/>
    </vehicle>
  </model>
  <analysis>
    <!-- 4.5 s: the crossing (3 m of plate plus the 0.5 m wheelbase from the approach) and some free vibration. -->
    <transient dt="0.001" duration="4.5" integrator="newmark"/>
    <!-- 3 % damping, as in the seed paper, at the first two vertical bending modes (modes 1 and 4). -->
    <rayleigh zeta="0.03" mode1="1" mode2="4"/>
    <!-- The paper iterates until the bridge displacement stops changing (its section 2.4) and
         gives no tolerance. At 1e-9 of the displacement, accelerations, which the step divides
         by beta dt^2, agree with the monolithic coupling to 1.5e-7 of their peaks (1.5e-6 at 1e-8). -->
    <vbi coupling="iterative" tolerance="1e-9" max_iterations="50"/>
  </analysis>
  <recorders>
    <node_history name="midspan" node="@1.5,0,0" dofs="uz"/>
    <node_history name="midspan_acc" node="@1.5,0,0" dofs="uz" quantity="acceleration"/>
  </recorders>
</trestle>
