<?xml version="1.0"?>
<!-- A five-axle tractor with semi-trailer at the EU limit of 40 t (Directive 96/53/EC): steer
     axle 7.0 t, driving axle 11.5 t, tridem 3 x 7.167 t; axles at 0, 3.6, 10.9, 12.2 and 13.5 m
     behind the steer axle, fifth wheel 3.1 m behind it, track 2.0 m. Tractor and trailer are two
     bodies hinged at the fifth wheel, which carries 10.2 t. Every x is from the tractor's centre
     of mass. Springs, unsprung masses and inertias (uniform boxes) are representative; the
     centres of mass and suspension stiffnesses are chosen so that the static axle loads are
     those above (README.md gives the statics). Axle values are axle totals. -->
<fragment version="1">
  <tractor_semitrailer id="five-axle-tractor-semitrailer" body_mass="6500" pitch_inertia="2.29e4" roll_inertia="6.77e3"
                       hitch_x="-2.204615" trailer_mass="29300" trailer_x="-8.136697"
                       trailer_pitch_inertia="4.67e5" trailer_roll_inertia="3.05e4">
    <axle x="0.895385"   track="2.0" ks="1.118816e6" cs="5.0e3" wheel_mass="700"  kt="1.6e6" ct="2.0e3"/>
    <axle x="-2.704615"  track="2.0" ks="1.547564e6" cs="1.0e4" wheel_mass="1100" kt="3.5e6" ct="2.0e3"/>
    <axle x="-10.004615" track="2.0" ks="8.0e5" cs="8.0e3" wheel_mass="800" kt="3.5e6" ct="2.0e3" body="trailer"/>
    <axle x="-11.304615" track="2.0" ks="8.0e5" cs="8.0e3" wheel_mass="800" kt="3.5e6" ct="2.0e3" body="trailer"/>
    <axle x="-12.604615" track="2.0" ks="8.0e5" cs="8.0e3" wheel_mass="800" kt="3.5e6" ct="2.0e3" body="trailer"/>
  </tractor_semitrailer>
</fragment>
