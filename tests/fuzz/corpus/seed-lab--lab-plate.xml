<?xml version="1.0"?>
<!-- Static and modal analysis of the seed paper's lab plate, beside its Table 3. -->
<trestle version="1" title="Seed lab plate: 3 m x 0.8 m x 12 mm Q235 steel grillage">
  <model dimension="3">
    <include file="lab-plate-model.xml"/>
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
