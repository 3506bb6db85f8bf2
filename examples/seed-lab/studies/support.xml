<?xml version="1.0"?>
<!-- The seed paper's section 5.3 (Tables 10, 11), at 1.0 m/s on the middle lane:
     model 1, pad (pin) at one end and roller at the other: the deck as it is;
     model 2, pads at both ends: both supports pinned (also restrained along x);
     model 3, plates at both ends: pinned, with a rotational stiffness of 6.69 kN*m/rad on each
       support line, calibrated so that the midspan deflection peak equals the paper's measured
       6.536 mm (Table 10). The accelerations of model 3, and everything of model 2, are
       predictions. -->
<study version="1" name="support" deck="../lab-crossing.xml" title="Seed lab crossing against support model (seed Tables 10, 11)">
  <parameter name="support_model">
    <option value="1"/>
    <option value="2">
      <set element="//grillage[@id='plate']/support[2]" attribute="type" value="pin"/>
    </option>
    <option value="3">
      <set element="//grillage[@id='plate']/support[2]" attribute="type" value="pin"/>
      <set element="//grillage[@id='plate']/support" attribute="kry" value="6690"/>
    </option>
  </parameter>
  <result name="midspan_displacement" unit="m" history="midspan"/>
  <result name="midspan_acceleration" unit="m/s^2" history="midspan_acc"/>
  <result name="vehicle_acceleration" unit="m/s^2" history="vehicle_car" channel="body_az"/>
</study>
