<?xml version="1.0"?>
<!-- The seed paper's lab vehicle (its section 3.1): 45.24 kg on four rubber wheels, with the
     measured stiffness and damping of its Table 1. The paper gives neither the geometry nor the
     mass split nor the inertias; the values below are assumptions, explained in README.md:
     wheelbase 0.5 m, track 0.4 m, centre of mass midway, 1 kg per wheel, body inertias of a
     uniform 0.6 m x 0.4 m x 0.1 m box of the body mass. -->
<fragment version="1">
  <full_car id="seed-lab-vehicle" body_mass="41.24" pitch_inertia="1.272" roll_inertia="0.584">
    <!-- front wheels: tyre 96.97 N/mm, 332.40 N s/m; front damping spring 14.58 N/mm, 440.91 N s/m -->
    <wheel x="0.25"  y="0.2"  ks="14580" cs="440.91" wheel_mass="1.0" kt="96970" ct="332.40"/>
    <wheel x="0.25"  y="-0.2" ks="14580" cs="440.91" wheel_mass="1.0" kt="96970" ct="332.40"/>
    <!-- rear wheels: rear damping spring 45.65 N/mm, 780.17 N s/m -->
    <wheel x="-0.25" y="0.2"  ks="45650" cs="780.17" wheel_mass="1.0" kt="96970" ct="332.40"/>
    <wheel x="-0.25" y="-0.2" ks="45650" cs="780.17" wheel_mass="1.0" kt="96970" ct="332.40"/>
  </full_car>
</fragment>
