<?xml version="1.0" encoding="UTF-8"?>
<!-- Actor types of the testbed (drivevlm_sumo/actors.py has their table). The ego is driven
     by the product, not by SUMO.
     SUMO sees the ego 0.5 m wider than it is (EgoConfig.width_m is what collides): SUMO
     assumes a vehicle lies along its lane, and the ego may not, so traffic keeps a margin. -->
<additional>
    <vType id="ego" vClass="passenger" length="4.6" width="2.4" minGap="0.5" color="220,30,30"
           accel="3.0" decel="8.0" emergencyDecel="9.0" sigma="0" latAlignment="center"/>
    <!-- passenger cars: natural flow, obey lights -->
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6"
           decel="4.5" emergencyDecel="9.0" sigma="0.5" speedFactor="normc(1.0,0.1,0.7,1.3)"
           tau="1.0" latAlignment="center" lcStrategic="1.0" lcSpeedGain="1.0"
           jmIgnoreFoeProb="0" color="60,110,220"/>
    <!-- motorcycles: short gaps, assertive sublane lane changing, frequent cut-ins -->
    <vType id="motorcycle" vClass="motorcycle" length="2.2" width="0.8" minGap="1.0"
           accel="4.0" decel="6.0" emergencyDecel="9.0" sigma="0.6" tau="0.6"
           speedFactor="normc(1.1,0.1,0.8,1.4)" latAlignment="arbitrary" minGapLat="0.5"
           maxSpeedLat="2.0" lcAssertive="3.0" lcSpeedGain="5.0" lcCooperative="0.2"
           lcPushy="0.8" lcSublane="5.0" lcImpatience="1.0" lcKeepRight="0"
           color="230,150,30"/>
    <!-- bicycles: low speed, ride at the right edge of the lane so that cars overtake -->
    <vType id="bicycle" vClass="bicycle" length="1.8" width="0.65" minGap="1.0" accel="1.2"
           decel="3.0" maxSpeed="5.5" speedFactor="normc(1.0,0.1,0.7,1.2)" sigma="0.3"
           latAlignment="right" minGapLat="0.5" maxSpeedLat="1.0" color="40,180,80"/>
    <vType id="pedestrian" vClass="pedestrian" length="0.3" width="0.5" maxSpeed="1.5"
           color="240,60,200"/>
    <!-- the long-tail events' dog (sim/longtail.py): a walker the size of a labrador -->
    <vType id="dog" vClass="pedestrian" length="0.8" width="0.35" height="0.6" maxSpeed="4.0"
           color="160,255,80"/>
</additional>
