<?xml version="1.0"?>
<!-- The seed paper's Tables 5-7: vehicle weights 26.04 to 64.44 kg (mass ratios 0.115 to 0.285
     of the 226.08 kg plate), made by adding or removing counterweight at the body's centre of
     mass of the 45.24 kg lab vehicle, at 1.0 m/s on the middle lane. -->
<study version="1" name="mass" deck="../lab-crossing.xml" title="Seed lab crossing against vehicle mass (seed Tables 6, 7)">
  <parameter name="added_mass" unit="kg" element="//vehicle[@id='car']" attribute="added_mass" values="-19.2 -9.6 0 9.6 19.2"/>
  <result name="midspan_displacement" unit="m" history="midspan"/>
  <result name="midspan_acceleration" unit="m/s^2" history="midspan_acc"/>
  <result name="vehicle_acceleration" unit="m/s^2" history="vehicle_car" channel="body_az"/>
</study>
