<?xml version="1.0"?>
<!-- The seed paper's Table 4: the lab vehicle at 0.5, 1.0 and 1.5 m/s on the middle lane. Each
     speed runs until the vehicle has left the plate and the plate has vibrated 0.5 s more. -->
<study version="1" name="speed" deck="../lab-crossing.xml" title="Seed lab crossing against speed (seed Table 4)">
  <parameter name="speed" unit="m/s">
    <option value="0.5">
      <set element="//vehicle[@id='car']" attribute="speed" value="0.5"/>
      <set element="//transient" attribute="duration" value="8.5"/>
    </option>
    <option value="1.0"/>
    <option value="1.5">
      <set element="//vehicle[@id='car']" attribute="speed" value="1.5"/>
      <set element="//transient" attribute="duration" value="3.2"/>
    </option>
  </parameter>
  <result name="midspan_displacement" unit="m" history="midspan"/>
  <result name="midspan_acceleration" unit="m/s^2" history="midspan_acc"/>
  <result name="vehicle_acceleration" unit="m/s^2" history="vehicle_car" channel="body_az"/>
</study>
