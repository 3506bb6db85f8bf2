<?xml version="1.0"?>
<!-- The seed paper's measuring span: a 3 m x 0.8 m x 0.012 m Q235 steel plate, 226.08 kg,
     supported 0.1 m from each end (pad at one end, roller at the other), as a grillage. -->
<trestle version="1" title="Seed lab plate: 3 m x 0.8 m x 12 mm Q235 steel grillage">
  <model dimension="3">
    <!-- Q235: E = 206 GPa, nu = 0.3 (GB 50017-2017, Table 4.4.8); density 7850 kg/m^3 gives the paper's 226.08 kg. -->
    <material id="q235" E="2.06e11" nu="0.3" density="7850"/>
    <grillage id="plate" length="3.0" width="0.8" n_lines="5" n_div="30" thickness="0.012" material="q235">
      <support x="0.1" type="pin"/>
      <support x="2.9" type="roller"/>
    </grillage>
    <nodal_load node="@1.5,0,0" fz="-120"/>
  </model>
  <analysis><modal n_modes="8"/></analysis>
  <references>
    <displacement label="Seed Table 3, FE (ANSYS BEAM44 grillage)" node="@1.5,0,0" dof="uz" value="-2.451e-3"/>
    <displacement label="Seed Table 3, measured (12 kg at midspan)" node="@1.5,0,0" dof="uz" value="-2.567e-3"/>
    <frequency label="Seed Table 3, FE (ANSYS BEAM44 grillage)" direction="z" value="3.1343"/>
    <frequency label="Seed Table 3, measured (hammer test)" direction="z" value="3.000"/>
  </references>
</trestle>
