<?xml version="1.0"?>
<!-- The seed paper's measuring span as a grillage: a 3 m x 0.8 m x 0.012 m Q235 steel plate,
     226.08 kg, supported 0.1 m from each end, pad (pin) at one end and roller at the other.
     Shared by lab-plate.xml (static, modal) and lab-crossing.xml (the vehicle crossing). -->
<fragment version="1">
  <!-- Q235: E = 206 GPa, nu = 0.3 (GB 50017-2017, Table 4.4.8); 7850 kg/m^3 gives the paper's 226.08 kg. -->
  <material id="q235" E="2.06e11" nu="0.3" density="7850"/>
  <grillage id="plate" length="3.0" width="0.8" n_lines="5" n_div="30" thickness="0.012" material="q235">
    <support x="0.1" type="pin"/>
    <support x="2.9" type="roller"/>
  </grillage>
</fragment>
