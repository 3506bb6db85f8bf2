<?xml version="1.0"?>
<!-- Not in the paper: the lab crossing at 1.0 m/s on ISO 8608 roads of classes A to C, three
     random profiles (seeds) each, both wheel tracks alike. A road profile at this scale is a
     demonstration of the study, not a model of the lab floor. -->
<study version="1" name="roughness" deck="../lab-crossing.xml" title="Seed lab crossing on rough roads (ISO 8608)">
  <parameter name="class">
    <option value="A">
      <set element="//road[@id='floor']" attribute="type" value="iso8608"/>
      <set element="//road[@id='floor']" attribute="class" value="A"/>
    </option>
    <option value="B">
      <set element="//road[@id='floor']" attribute="type" value="iso8608"/>
      <set element="//road[@id='floor']" attribute="class" value="B"/>
    </option>
    <option value="C">
      <set element="//road[@id='floor']" attribute="type" value="iso8608"/>
      <set element="//road[@id='floor']" attribute="class" value="C"/>
    </option>
  </parameter>
  <parameter name="seed" element="//road[@id='floor']" attribute="seed" values="1 2 3"/>
  <result name="midspan_displacement" unit="m" history="midspan"/>
  <result name="midspan_acceleration" unit="m/s^2" history="midspan_acc"/>
  <result name="vehicle_acceleration" unit="m/s^2" history="vehicle_car" channel="body_az"/>
  <result name="least_wheel_force" unit="N" history="contact_forces" channel="car_wheel3_P" peak="min"/>
</study>
