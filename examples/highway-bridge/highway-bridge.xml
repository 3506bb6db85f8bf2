<?xml version="1.0"?>
<!-- A three-span continuous highway bridge, 30 + 40 + 30 m, as a five-girder grillage: its
     influence lines, a parked truck, and a 40 t five-axle truck crossing at 25 m/s on an
     ISO 8608 class B road, with the DAFs of the midspan moment and of a pier reaction.
     README.md walks through it; bridge-model.xml is the bridge. -->
<trestle version="1" title="Highway bridge: 30 + 40 + 30 m five-girder grillage, 40 t truck at 25 m/s on a class B road">
  <model dimension="3">
    <include file="bridge-model.xml"/>
    <include file="../vehicles/five-axle-tractor-semitrailer.xml"/>
    <road id="class-b" type="iso8608" class="B" seed="17"/>
    <!-- In the slow lane, 1.75 m right of the centre line; its centre of mass starts 20 m before
         the bridge, so it arrives settled on the approach road. -->
    <vehicle id="truck" type="five-axle-tractor-semitrailer" grillage="deck" offset="-1.75" speed="25" start="-20"
             road="class-b"/>
  </model>
  <analysis>
    <!-- 5.4 s: 20 m of approach, 100 m of bridge and the 13.5 m truck, at 25 m/s. -->
    <transient dt="0.002" duration="5.4"/>
    <rayleigh zeta="0.02" mode1="1" mode2="4"/>
    <!-- Peaks (and the DAFs' static crawl) while a wheel is on the bridge. -->
    <vbi coupling="iterative" tolerance="1e-9" peaks="on_bridge"/>
    <influence>
      <!-- A unit load along the truck's lane, and across the deck for the influence surface. -->
      <line id="unit" step="0.5" grillage="deck" offset="-1.75" surface="true"/>
      <!-- The truck itself moved along its lane: its static axle loads. -->
      <line id="truck" load="five-axle-tractor-semitrailer" step="0.5" grillage="deck" offset="-1.75"/>
    </influence>
  </analysis>
  <recorders>
    <!-- Girder 2 (y = -2.5 m) is the one under the truck's right wheels. -->
    <node_history name="midspan" node="@50,-2.5,0" dofs="uz"/>
    <!-- The member of girder 2 that ends at midspan: My2 is the moment there (sagging negative). -->
    <element_forces name="girder" element="deck.L2.30"/>
    <!-- The pier at x = 30 m under girder 2. -->
    <reaction_history name="pier" node="@30,-2.5,0" dofs="uz"/>
  </recorders>
</trestle>
