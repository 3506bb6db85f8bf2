<?xml version="1.0"?>
<!-- Not in the paper: the lab crossing at 1.0 m/s with time steps from 4 ms to 0.25 ms, to see
     how the peaks converge (Newmark's average acceleration is second order in dt). -->
<study version="1" name="time-step" deck="../lab-crossing.xml" title="Seed lab crossing against the time step">
  <parameter name="dt" unit="s" element="//transient" attribute="dt" values="0.004 0.002 0.001 0.0005 0.00025"/>
  <result name="midspan_displacement" unit="m" history="midspan"/>
  <result name="midspan_acceleration" unit="m/s^2" history="midspan_acc"/>
  <result name="vehicle_acceleration" unit="m/s^2" history="vehicle_car" channel="body_az"/>
</study>
