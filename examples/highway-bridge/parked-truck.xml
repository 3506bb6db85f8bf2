<?xml version="1.0"?>
<!-- The highway-bridge example's truck parked where its static midspan moment is largest:
     trestle static with the truck's axle loads (README.md). -->
<trestle version="1" title="Highway bridge: the 40 t truck parked for the largest midspan deflection">
  <model dimension="3">
    <include file="bridge-model.xml"/>
    <include file="../vehicles/five-axle-tractor-semitrailer.xml"/>
    <!-- Its centre of mass 57.1 m from the bridge's start, where the influence line of the
         midspan deflection puts the truck for its largest value (a step of that line). -->
    <vehicle id="truck" type="five-axle-tractor-semitrailer" grillage="deck" offset="-1.75" speed="0" start="57.104615"/>
  </model>
</trestle>
