<?xml version="1.0"?>
<!-- The seed paper's Tables 8, 9: the left and right lanes 10 cm either side of the middle one
     (y is to the vehicle's left), at 1.0 m/s. The bridge responses are at the plate's centre line. -->
<study version="1" name="lane" deck="../lab-crossing.xml" title="Seed lab crossing against lane (seed Tables 8, 9)">
  <parameter name="offset" unit="m" element="//vehicle[@id='car']" attribute="offset" values="0.1 0 -0.1"/>
  <result name="midspan_displacement" unit="m" history="midspan"/>
  <result name="midspan_acceleration" unit="m/s^2" history="midspan_acc"/>
  <result name="vehicle_acceleration" unit="m/s^2" history="vehicle_car" channel="body_az"/>
</study>
