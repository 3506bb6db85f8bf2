<?xml version="1.0"?>
<!-- A taut string: two cables of 2 m at 1 kN of pretension between fixed anchors, pushed
     sideways at the middle. Only their geometric stiffness T / L resists, so the plugin is
     given on the command line (trestle static taut-string.xml --plugin example_plugin.so). -->
<trestle version="1" title="Taut string, 2 x 2 m at 1 kN, 100 N at the middle">
  <model dimension="2">
    <material id="steel" E="2.0e11" nu="0.3" density="7850"/>
    <node id="left"/> <node id="middle" x="2"/> <node id="right" x="4"/>
    <fix node="left" dofs="ux uz ry"/>
    <fix node="right" dofs="ux uz ry"/>
    <!-- Cables carry no moment: the middle node's rotation has nothing to resist it. -->
    <fix node="middle" dofs="ry"/>
    <cable id="c1" n1="left" n2="middle" material="steel" A="1.0e-5" pretension="1000"/>
    <cable id="c2" n1="middle" n2="right" material="steel" A="1.0e-5" pretension="1000"/>
    <nodal_load node="middle" fz="-100"/>
  </model>
  <references>
    <!-- Two strings of T / (L/2) each: uz = -P L / (4 T) = -100 * 4 / 4000. -->
    <displacement label="hand: -P L / (4 T)" node="middle" dof="uz" value="-0.1"/>
  </references>
</trestle>
