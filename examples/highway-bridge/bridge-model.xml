<?xml version="1.0"?>
<!-- The bridge of the highway-bridge example (README.md): 30 + 40 + 30 m, five girders at
     2.5 m, as a grillage of frame3d members. Sections are representative of a prestressed
     concrete girder deck under a 0.22 m slab, not a particular bridge. -->
<fragment version="1">
    <material id="concrete" E="3.4e10" nu="0.2" density="2500"/>
    <!-- A girder with its 2.5 m of slab; Ip = J: the torsional mass rho J, as OpenSees takes it. -->
    <section id="girder" A="1.2" Iy="0.55" Iz="0.6" J="0.03" Ip="0.03"/>
    <!-- The slab between girders, a 1.75 m strip per transverse member (about the stations' spacing). -->
    <section id="slab" A="0.385" Iy="0.00155" Iz="0.0983" J="0.0031"/>
    <!-- Spans give the support lines: a pin at x = 0, rollers at the piers (30, 70) and at 100 m.
         20 divisions a span put stations at every midspan (15, 50, 85 m). -->
    <grillage id="deck" spans="30 40 30" n_div="20" width="10" n_lines="5" material="concrete"
              longitudinal_section="girder" transverse_section="slab"/>
</fragment>
