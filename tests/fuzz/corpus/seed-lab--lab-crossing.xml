<?xml version="1.0"?>
<!-- The seed paper's driving test (its section 4): the 45.24 kg lab vehicle crosses the lab
     plate on the middle lane at 1.0 m/s, arriving at constant speed on a rigid approach. -->
<trestle version="1" title="Seed lab crossing: 45.24 kg vehicle at 1.0 m/s, middle lane">
  <model dimension="3">
    <include file="lab-plate-model.xml"/>
    <include file="../vehicles/seed-lab-vehicle.xml"/>
    <!-- The centre of mass starts 0.5 m before the plate, so all four wheels are on the approach. -->
    <vehicle id="car" type="seed-lab-vehicle" grillage="plate" offset="0" speed="1.0" start="-0.5">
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
    <vbi coupling="iterative" tolerance="1e-8" max_iterations="50"/>
  </analysis>
  <recorders>
    <node_history name="midspan" node="@1.5,0,0" dofs="uz"/>
    <node_history name="midspan_acc" node="@1.5,0,0" dofs="uz" quantity="acceleration"/>
  </recorders>
</trestle>
