<?xml version="1.0"?>
<!-- A three-axle truck with the axle loads and spacing of the AASHTO LRFD design truck
     (HS20-44: 35.6 kN, 142.3 kN, 142.3 kN; axles 4.3 m apart, the rear spacing at its minimum
     of 4.3 m), total 32.6 t, track 2.0 m. Springs, dashpots and unsprung masses are
     representative, not a particular vehicle; the front suspension stiffness and the centre of
     mass are chosen so that the static axle loads are the design ones
     (README.md gives the statics). Axle values are totals for the axle's two wheel stations. -->
<fragment version="1">
  <truck id="three-axle-truck" body_mass="30141" pitch_inertia="2.5e5" roll_inertia="2.57e4">
    <axle x="5.780"  track="2.0" ks="2.031e5" cs="5.0e3" wheel_mass="500"  kt="1.6e6" ct="2.0e3"/>
    <axle x="1.480"  track="2.0" ks="1.0e6"   cs="1.0e4" wheel_mass="1000" kt="3.5e6" ct="2.0e3"/>
    <axle x="-2.820" track="2.0" ks="1.0e6"   cs="1.0e4" wheel_mass="1000" kt="3.5e6" ct="2.0e3"/>
  </truck>
</fragment>
