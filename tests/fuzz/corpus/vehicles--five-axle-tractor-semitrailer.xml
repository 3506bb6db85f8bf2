<?xml version="1.0"?>
<!-- A five-axle tractor with semi-trailer at the EU limit of 40 t (Directive 96/53/EC): steer
     axle 7.0 t, driving axle 11.5 t, tridem 3 x 7.17 t; axles at 0, 3.6, 10.9, 12.2 and 13.5 m
     behind the steer axle, track 2.0 m. Simplification: tractor and trailer form ONE rigid body
     (the fifth-wheel articulation is not modelled), which overstates the coupling between the
     front and rear axles' pitch. Springs and unsprung masses are representative; suspension
     stiffnesses and the centre of mass are chosen so that the static axle loads are those above
     (README.md gives the statics). Axle values are axle totals. -->
<fragment version="1">
  <truck id="five-axle-tractor-semitrailer" body_mass="35800" pitch_inertia="7.6e5" roll_inertia="3.06e4">
    <axle x="7.554"  track="2.0" ks="1.079e6" cs="5.0e3" wheel_mass="700"  kt="1.6e6" ct="2.0e3"/>
    <axle x="3.954"  track="2.0" ks="1.5146e6" cs="1.0e4" wheel_mass="1100" kt="3.5e6" ct="2.0e3"/>
    <axle x="-3.346" track="2.0" ks="8.0e5"   cs="8.0e3" wheel_mass="800"  kt="3.5e6" ct="2.0e3"/>
    <axle x="-4.646" track="2.0" ks="8.0e5"   cs="8.0e3" wheel_mass="800"  kt="3.5e6" ct="2.0e3"/>
    <axle x="-5.946" track="2.0" ks="8.0e5"   cs="8.0e3" wheel_mass="800"  kt="3.5e6" ct="2.0e3"/>
  </truck>
</fragment>
