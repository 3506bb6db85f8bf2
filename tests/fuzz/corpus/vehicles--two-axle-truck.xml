<?xml version="1.0"?>
<!-- A two-axle rigid truck at the EU limit of 18.5 t (Council Directive 96/53/EC as amended:
     18 t for a two-axle motor vehicle, 11.5 t on a driving axle; here 7.0 t + 11.5 t), wheelbase
     4.5 m, track 2.0 m. Springs, dashpots and unsprung masses are representative values for a
     steel-sprung truck of this size (single tyres in front, twin tyres behind), not a particular
     vehicle; the centre of mass is placed so that the static axle loads are 7.0 t and 11.5 t
     (README.md gives the statics). Axle values are totals for the axle's two wheel stations. -->
<fragment version="1">
  <truck id="two-axle-truck" body_mass="16700" pitch_inertia="6.8e4" roll_inertia="1.43e4">
    <axle x="2.802"  track="2.0" ks="4.0e5" cs="5.0e3" wheel_mass="700"  kt="1.6e6" ct="2.0e3"/>
    <axle x="-1.698" track="2.0" ks="1.0e6" cs="1.0e4" wheel_mass="1100" kt="3.5e6" ct="2.0e3"/>
  </truck>
</fragment>
