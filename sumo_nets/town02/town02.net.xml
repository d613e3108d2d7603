<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":b100_0" function="internal">
        <lane id=":b100_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="98.40,7.20 98.05,4.75 97.00,3.00 95.25,1.95 92.80,1.60"/>
    </edge>
    <edge id=":b100_1" function="internal">
        <lane id=":b100_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="98.40,7.20 98.95,3.35 100.60,0.60 103.35,-1.05 107.20,-1.60"/>
    </edge>
    <edge id=":b100_2" function="internal">
        <lane id=":b100_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="107.20,1.60 104.75,1.95 103.00,3.00 102.88,3.20"/>
    </edge>
    <edge id=":b100_3" function="internal">
        <lane id=":b100_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="107.20,1.60 92.80,1.60"/>
    </edge>
    <edge id=":b100_6" function="internal">
        <lane id=":b100_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="102.88,3.20 101.95,4.75 101.60,7.20"/>
    </edge>
    <edge id=":b100_4" function="internal">
        <lane id=":b100_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="92.80,-1.60 107.20,-1.60"/>
    </edge>
    <edge id=":b100_5" function="internal">
        <lane id=":b100_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="92.80,-1.60 96.65,-1.05 96.80,-0.96"/>
    </edge>
    <edge id=":b100_7" function="internal">
        <lane id=":b100_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="96.80,-0.96 99.40,0.60 101.05,3.35 101.60,7.20"/>
    </edge>
    <edge id=":b100_c0" function="crossing" crossingEdges="b100_c70 c70_b100">
        <lane id=":b100_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,5.20 96.80,5.20" outlineShape="103.30,7.20 96.70,7.20 92.80,3.20 92.80,5.20 94.80,7.20 96.80,7.20 92.80,3.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.31,5.98"/>
    </edge>
    <edge id=":b100_c1" function="crossing" crossingEdges="b100_b150 b150_b100">
        <lane id=":b100_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,-3.20 105.20,3.20" outlineShape="107.20,-3.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.53,5.31 103.20,3.20 103.20,-3.20"/>
    </edge>
    <edge id=":b100_c2" function="crossing" crossingEdges="b100_b50 b50_b100">
        <lane id=":b100_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,3.20 94.80,-3.20" outlineShape="92.80,3.20 92.80,-3.20 96.80,-5.20 92.80,-5.20 92.80,-3.20 96.80,-3.20 96.80,3.20 96.47,5.31 96.36,4.98 95.80,4.20 95.02,3.64 94.02,3.31"/>
    </edge>
    <edge id=":b100_w0" function="walkingarea">
        <lane id=":b100_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,3.20 92.80,5.20 94.80,7.20 96.80,7.20 96.69,5.98 96.36,4.98 95.80,4.20 95.02,3.64 94.02,3.31"/>
    </edge>
    <edge id=":b100_w1" function="walkingarea">
        <lane id=":b100_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,7.20 105.20,7.20 107.20,5.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.31,5.98"/>
    </edge>
    <edge id=":b100_w2" function="walkingarea">
        <lane id=":b100_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="103.20,-3.20 107.20,-3.20 107.20,-5.20 92.80,-5.20 92.80,-3.20 96.80,-3.20"/>
    </edge>
    <edge id=":b150_0" function="internal">
        <lane id=":b150_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="148.40,7.20 148.05,4.75 147.00,3.00 145.25,1.95 142.80,1.60"/>
    </edge>
    <edge id=":b150_1" function="internal">
        <lane id=":b150_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="148.40,7.20 148.95,3.35 150.60,0.60 153.35,-1.05 157.20,-1.60"/>
    </edge>
    <edge id=":b150_2" function="internal">
        <lane id=":b150_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="157.20,1.60 154.75,1.95 153.00,3.00 152.88,3.20"/>
    </edge>
    <edge id=":b150_3" function="internal">
        <lane id=":b150_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="157.20,1.60 142.80,1.60"/>
    </edge>
    <edge id=":b150_6" function="internal">
        <lane id=":b150_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="152.88,3.20 151.95,4.75 151.60,7.20"/>
    </edge>
    <edge id=":b150_4" function="internal">
        <lane id=":b150_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="142.80,-1.60 157.20,-1.60"/>
    </edge>
    <edge id=":b150_5" function="internal">
        <lane id=":b150_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="142.80,-1.60 146.65,-1.05 146.80,-0.96"/>
    </edge>
    <edge id=":b150_7" function="internal">
        <lane id=":b150_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="146.80,-0.96 149.40,0.60 151.05,3.35 151.60,7.20"/>
    </edge>
    <edge id=":b150_c0" function="crossing" crossingEdges="b150_m150 m150_b150">
        <lane id=":b150_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,5.20 146.80,5.20" outlineShape="153.30,7.20 146.70,7.20 142.80,3.20 142.80,5.20 144.80,7.20 146.80,7.20 142.80,3.20 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.31,5.98"/>
    </edge>
    <edge id=":b150_c1" function="crossing" crossingEdges="b150_se se_b150">
        <lane id=":b150_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.20,-3.20 155.20,3.20" outlineShape="157.20,-3.20 157.20,3.30 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.53,5.31 153.20,3.20 153.20,-3.20"/>
    </edge>
    <edge id=":b150_c2" function="crossing" crossingEdges="b150_b100 b100_b150">
        <lane id=":b150_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.80,3.20 144.80,-3.20" outlineShape="142.80,3.20 142.80,-3.20 146.80,-5.20 142.80,-5.20 142.80,-3.20 146.80,-3.20 146.80,3.20 146.47,5.31 146.36,4.98 145.80,4.20 145.02,3.64 144.02,3.31"/>
    </edge>
    <edge id=":b150_w0" function="walkingarea">
        <lane id=":b150_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="142.80,3.20 142.80,5.20 144.80,7.20 146.80,7.20 146.69,5.98 146.36,4.98 145.80,4.20 145.02,3.64 144.02,3.31"/>
    </edge>
    <edge id=":b150_w1" function="walkingarea">
        <lane id=":b150_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="153.20,7.20 155.20,7.20 157.20,5.20 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.31,5.98"/>
    </edge>
    <edge id=":b150_w2" function="walkingarea">
        <lane id=":b150_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="153.20,-3.20 157.20,-3.20 157.20,-5.20 142.80,-5.20 142.80,-3.20 146.80,-3.20"/>
    </edge>
    <edge id=":b50_0" function="internal">
        <lane id=":b50_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.20" shape="52.00,1.60 48.00,1.60"/>
    </edge>
    <edge id=":b50_1" function="internal">
        <lane id=":b50_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.20" shape="48.00,-1.60 52.00,-1.60"/>
    </edge>
    <edge id=":b50_c0" function="crossing" crossingEdges="b50_b100 b100_b50">
        <lane id=":b50_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="50.00,-3.20 50.00,3.20" outlineShape="52.00,-3.20 52.00,3.20 48.00,4.20 48.00,5.20 52.00,5.20 52.00,3.20 48.00,3.20 48.00,-3.20"/>
    </edge>
    <edge id=":b50_w0" function="walkingarea">
        <lane id=":b50_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="48.00,3.20 48.00,5.20 52.00,5.20 52.00,3.20 48.00,3.20"/>
    </edge>
    <edge id=":b50_w1" function="walkingarea">
        <lane id=":b50_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="48.00,-3.20 52.00,-3.20 52.00,-5.20 48.00,-5.20 48.00,-3.20"/>
    </edge>
    <edge id=":c130_0" function="internal">
        <lane id=":c130_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="98.40,137.20 98.40,122.80"/>
    </edge>
    <edge id=":c130_1" function="internal">
        <lane id=":c130_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="98.40,137.20 98.95,133.35 99.04,133.20"/>
    </edge>
    <edge id=":c130_6" function="internal">
        <lane id=":c130_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="99.04,133.20 100.60,130.60 103.35,128.95 107.20,128.40"/>
    </edge>
    <edge id=":c130_2" function="internal">
        <lane id=":c130_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="107.20,131.60 104.75,131.95 103.00,133.00 102.88,133.20"/>
    </edge>
    <edge id=":c130_3" function="internal">
        <lane id=":c130_3_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="107.20,131.60 103.35,131.05 100.60,129.40 99.04,126.80"/>
    </edge>
    <edge id=":c130_7" function="internal">
        <lane id=":c130_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="102.88,133.20 101.95,134.75 101.60,137.20"/>
    </edge>
    <edge id=":c130_8" function="internal">
        <lane id=":c130_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="99.04,126.80 98.95,126.65 98.40,122.80"/>
    </edge>
    <edge id=":c130_4" function="internal">
        <lane id=":c130_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="101.60,122.80 101.95,125.25 103.00,127.00 103.20,127.12"/>
    </edge>
    <edge id=":c130_5" function="internal">
        <lane id=":c130_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="101.60,122.80 101.60,137.20"/>
    </edge>
    <edge id=":c130_9" function="internal">
        <lane id=":c130_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.20,127.12 104.75,128.05 107.20,128.40"/>
    </edge>
    <edge id=":c130_c0" function="crossing" crossingEdges="c130_t100 t100_c130">
        <lane id=":c130_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,135.20 96.80,135.20" outlineShape="103.30,137.20 96.70,137.20 96.80,133.20 103.20,133.20 105.31,133.53 104.98,133.64 104.20,134.20 103.64,134.98 103.31,135.98"/>
    </edge>
    <edge id=":c130_c1" function="crossing" crossingEdges="c130_m150 m150_c130">
        <lane id=":c130_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,126.80 105.20,133.20" outlineShape="107.20,126.70 107.20,133.30 105.98,133.31 104.98,133.64 104.20,134.20 103.64,134.98 103.53,135.31 103.20,133.20 103.20,126.80 103.53,124.69 103.64,125.02 104.20,125.80 104.98,126.36 105.98,126.69"/>
    </edge>
    <edge id=":c130_c2" function="crossing" crossingEdges="c130_c70 c70_c130">
        <lane id=":c130_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,124.80 103.20,124.80" outlineShape="96.70,122.80 103.30,122.80 103.31,124.02 103.64,125.02 104.20,125.80 104.98,126.36 105.31,126.47 103.20,126.80 96.80,126.80"/>
    </edge>
    <edge id=":c130_w0" function="walkingarea">
        <lane id=":c130_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="96.80,126.80 96.80,122.80 94.80,122.80 94.80,137.20 96.80,137.20 96.80,133.20"/>
    </edge>
    <edge id=":c130_w1" function="walkingarea">
        <lane id=":c130_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,137.20 105.20,137.20 107.20,135.20 107.20,133.20 105.98,133.31 104.98,133.64 104.20,134.20 103.64,134.98 103.31,135.98"/>
    </edge>
    <edge id=":c130_w2" function="walkingarea">
        <lane id=":c130_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,126.80 107.20,124.80 105.20,122.80 103.20,122.80 103.31,124.02 103.64,125.02 104.20,125.80 104.98,126.36 105.98,126.69"/>
    </edge>
    <edge id=":c70_0" function="internal">
        <lane id=":c70_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="98.40,77.20 98.05,74.75 97.00,73.00 96.80,72.88"/>
    </edge>
    <edge id=":c70_1" function="internal">
        <lane id=":c70_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="98.40,77.20 98.40,62.80"/>
    </edge>
    <edge id=":c70_6" function="internal">
        <lane id=":c70_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="96.80,72.88 95.25,71.95 92.80,71.60"/>
    </edge>
    <edge id=":c70_2" function="internal">
        <lane id=":c70_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="101.60,62.80 101.60,77.20"/>
    </edge>
    <edge id=":c70_3" function="internal">
        <lane id=":c70_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="101.60,62.80 101.05,66.65 100.96,66.80"/>
    </edge>
    <edge id=":c70_7" function="internal">
        <lane id=":c70_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="100.96,66.80 99.40,69.40 96.65,71.05 92.80,71.60"/>
    </edge>
    <edge id=":c70_4" function="internal">
        <lane id=":c70_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="92.80,68.40 95.25,68.05 97.00,67.00 97.12,66.80"/>
    </edge>
    <edge id=":c70_5" function="internal">
        <lane id=":c70_5_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="92.80,68.40 96.65,68.95 99.40,70.60 100.96,73.20"/>
    </edge>
    <edge id=":c70_8" function="internal">
        <lane id=":c70_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="97.12,66.80 98.05,65.25 98.40,62.80"/>
    </edge>
    <edge id=":c70_9" function="internal">
        <lane id=":c70_9_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="100.96,73.20 101.05,73.35 101.60,77.20"/>
    </edge>
    <edge id=":c70_c0" function="crossing" crossingEdges="c70_c130 c130_c70">
        <lane id=":c70_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,75.20 96.80,75.20" outlineShape="103.30,77.20 96.70,77.20 96.69,75.98 96.36,74.98 95.80,74.20 95.02,73.64 94.69,73.53 96.80,73.20 103.20,73.20"/>
    </edge>
    <edge id=":c70_c1" function="crossing" crossingEdges="c70_b100 b100_c70">
        <lane id=":c70_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,64.80 103.20,64.80" outlineShape="96.70,62.80 103.30,62.80 103.20,66.80 96.80,66.80 94.69,66.47 95.02,66.36 95.80,65.80 96.36,65.02 96.69,64.02"/>
    </edge>
    <edge id=":c70_c2" function="crossing" crossingEdges="c70_m50 m50_c70">
        <lane id=":c70_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,73.20 94.80,66.80" outlineShape="92.80,73.30 92.80,66.70 94.02,66.69 95.02,66.36 95.80,65.80 96.36,65.02 96.47,64.69 96.80,66.80 96.80,73.20 96.47,75.31 96.36,74.98 95.80,74.20 95.02,73.64 94.02,73.31"/>
    </edge>
    <edge id=":c70_w0" function="walkingarea">
        <lane id=":c70_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,73.20 92.80,75.20 94.80,77.20 96.80,77.20 96.69,75.98 96.36,74.98 95.80,74.20 95.02,73.64 94.02,73.31"/>
    </edge>
    <edge id=":c70_w1" function="walkingarea">
        <lane id=":c70_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="103.20,73.20 103.20,77.20 105.20,77.20 105.20,62.80 103.20,62.80 103.20,66.80"/>
    </edge>
    <edge id=":c70_w2" function="walkingarea">
        <lane id=":c70_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,62.80 94.80,62.80 92.80,64.80 92.80,66.80 94.02,66.69 95.02,66.36 95.80,65.80 96.36,65.02 96.69,64.02"/>
    </edge>
    <edge id=":l70_0" function="internal">
        <lane id=":l70_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="-1.60,77.20 -1.60,62.80"/>
    </edge>
    <edge id=":l70_1" function="internal">
        <lane id=":l70_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-1.60,77.20 -1.05,73.35 -0.96,73.20"/>
    </edge>
    <edge id=":l70_6" function="internal">
        <lane id=":l70_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-0.96,73.20 0.60,70.60 3.35,68.95 7.20,68.40"/>
    </edge>
    <edge id=":l70_2" function="internal">
        <lane id=":l70_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="7.20,71.60 4.75,71.95 3.00,73.00 1.95,74.75 1.60,77.20"/>
    </edge>
    <edge id=":l70_3" function="internal">
        <lane id=":l70_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="7.20,71.60 3.35,71.05 0.60,69.40 -1.05,66.65 -1.60,62.80"/>
    </edge>
    <edge id=":l70_4" function="internal">
        <lane id=":l70_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,62.80 1.95,65.25 3.00,67.00 3.20,67.12"/>
    </edge>
    <edge id=":l70_5" function="internal">
        <lane id=":l70_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="1.60,62.80 1.60,77.20"/>
    </edge>
    <edge id=":l70_7" function="internal">
        <lane id=":l70_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,67.12 4.75,68.05 7.20,68.40"/>
    </edge>
    <edge id=":l70_c0" function="crossing" crossingEdges="l70_nw nw_l70">
        <lane id=":l70_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,75.20 -3.20,75.20" outlineShape="3.20,77.20 -3.20,77.20 -5.20,73.20 -5.20,77.20 -3.20,77.20 -3.20,73.20 3.20,73.20 5.31,73.53 4.98,73.64 4.20,74.20 3.64,74.98 3.31,75.98"/>
    </edge>
    <edge id=":l70_c1" function="crossing" crossingEdges="l70_m50 m50_l70">
        <lane id=":l70_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.20,66.80 5.20,73.20" outlineShape="7.20,66.70 7.20,73.30 3.20,77.20 5.20,77.20 7.20,75.20 7.20,73.40 3.20,77.20 3.20,62.80 3.31,64.02 3.64,65.02 4.20,65.80 4.98,66.36 5.98,66.69"/>
    </edge>
    <edge id=":l70_c2" function="crossing" crossingEdges="l70_sw sw_l70">
        <lane id=":l70_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,64.80 3.20,64.80" outlineShape="-3.20,62.80 3.20,62.80 3.31,64.02 3.64,65.02 4.20,65.80 4.98,66.36 5.31,66.47 3.20,66.80 -3.20,66.80"/>
    </edge>
    <edge id=":l70_w0" function="walkingarea">
        <lane id=":l70_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="-3.20,66.80 -3.20,62.80 -5.20,62.80 -5.20,77.20 -3.20,77.20 -3.20,73.20"/>
    </edge>
    <edge id=":l70_w1" function="walkingarea">
        <lane id=":l70_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,77.20 5.20,77.20 7.20,75.20 7.20,73.20 5.98,73.31 4.98,73.64 4.20,74.20 3.64,74.98 3.31,75.98"/>
    </edge>
    <edge id=":l70_w2" function="walkingarea">
        <lane id=":l70_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,66.80 7.20,64.80 5.20,62.80 3.20,62.80 3.31,64.02 3.64,65.02 4.20,65.80 4.98,66.36 5.98,66.69"/>
    </edge>
    <edge id=":m150_0" function="internal">
        <lane id=":m150_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="157.20,131.60 142.80,131.60"/>
    </edge>
    <edge id=":m150_1" function="internal">
        <lane id=":m150_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="157.20,131.60 153.35,131.05 153.20,130.96"/>
    </edge>
    <edge id=":m150_6" function="internal">
        <lane id=":m150_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="153.20,130.96 150.60,129.40 148.95,126.65 148.40,122.80"/>
    </edge>
    <edge id=":m150_2" function="internal">
        <lane id=":m150_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="151.60,122.80 151.95,125.25 153.00,127.00 154.75,128.05 157.20,128.40"/>
    </edge>
    <edge id=":m150_3" function="internal">
        <lane id=":m150_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="151.60,122.80 151.05,126.65 149.40,129.40 146.65,131.05 142.80,131.60"/>
    </edge>
    <edge id=":m150_4" function="internal">
        <lane id=":m150_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="142.80,128.40 145.25,128.05 147.00,127.00 147.12,126.80"/>
    </edge>
    <edge id=":m150_5" function="internal">
        <lane id=":m150_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="142.80,128.40 157.20,128.40"/>
    </edge>
    <edge id=":m150_7" function="internal">
        <lane id=":m150_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="147.12,126.80 148.05,125.25 148.40,122.80"/>
    </edge>
    <edge id=":m150_c0" function="crossing" crossingEdges="m150_r130 r130_m150">
        <lane id=":m150_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.20,126.80 155.20,133.20" outlineShape="157.20,126.70 157.20,133.30 153.20,135.20 157.20,135.20 157.20,133.20 153.20,133.20 153.20,126.80 153.53,124.69 153.64,125.02 154.20,125.80 154.98,126.36 155.98,126.69"/>
    </edge>
    <edge id=":m150_c1" function="crossing" crossingEdges="m150_b150 b150_m150">
        <lane id=":m150_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,124.80 153.20,124.80" outlineShape="146.70,122.80 153.30,122.80 157.20,126.80 157.20,124.80 155.20,122.80 153.20,122.80 157.20,126.80 142.80,126.80 144.02,126.69 145.02,126.36 145.80,125.80 146.36,125.02 146.69,124.02"/>
    </edge>
    <edge id=":m150_c2" function="crossing" crossingEdges="m150_c130 c130_m150">
        <lane id=":m150_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.80,133.20 144.80,126.80" outlineShape="142.80,133.30 142.80,126.70 144.02,126.69 145.02,126.36 145.80,125.80 146.36,125.02 146.47,124.69 146.80,126.80 146.80,133.20"/>
    </edge>
    <edge id=":m150_w0" function="walkingarea">
        <lane id=":m150_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="146.80,133.20 142.80,133.20 142.80,135.20 157.20,135.20 157.20,133.20 153.20,133.20"/>
    </edge>
    <edge id=":m150_w1" function="walkingarea">
        <lane id=":m150_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="157.20,126.80 157.20,124.80 155.20,122.80 153.20,122.80 153.31,124.02 153.64,125.02 154.20,125.80 154.98,126.36 155.98,126.69"/>
    </edge>
    <edge id=":m150_w2" function="walkingarea">
        <lane id=":m150_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="146.80,122.80 144.80,122.80 142.80,124.80 142.80,126.80 144.02,126.69 145.02,126.36 145.80,125.80 146.36,125.02 146.69,124.02"/>
    </edge>
    <edge id=":m50_0" function="internal">
        <lane id=":m50_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="48.40,77.20 48.05,74.75 47.00,73.00 45.25,71.95 42.80,71.60"/>
    </edge>
    <edge id=":m50_1" function="internal">
        <lane id=":m50_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="48.40,77.20 48.95,73.35 50.60,70.60 53.35,68.95 57.20,68.40"/>
    </edge>
    <edge id=":m50_2" function="internal">
        <lane id=":m50_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="57.20,71.60 54.75,71.95 53.00,73.00 52.88,73.20"/>
    </edge>
    <edge id=":m50_3" function="internal">
        <lane id=":m50_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="57.20,71.60 42.80,71.60"/>
    </edge>
    <edge id=":m50_6" function="internal">
        <lane id=":m50_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="52.88,73.20 51.95,74.75 51.60,77.20"/>
    </edge>
    <edge id=":m50_4" function="internal">
        <lane id=":m50_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="42.80,68.40 57.20,68.40"/>
    </edge>
    <edge id=":m50_5" function="internal">
        <lane id=":m50_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="42.80,68.40 46.65,68.95 46.80,69.04"/>
    </edge>
    <edge id=":m50_7" function="internal">
        <lane id=":m50_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="46.80,69.04 49.40,70.60 51.05,73.35 51.60,77.20"/>
    </edge>
    <edge id=":m50_c0" function="crossing" crossingEdges="m50_t50 t50_m50">
        <lane id=":m50_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="53.20,75.20 46.80,75.20" outlineShape="53.20,77.20 46.80,77.20 42.80,73.20 42.80,75.20 44.80,77.20 46.80,77.20 42.80,73.20 57.20,73.20 55.98,73.31 54.98,73.64 54.20,74.20 53.64,74.98 53.31,75.98"/>
    </edge>
    <edge id=":m50_c1" function="crossing" crossingEdges="m50_c70 c70_m50">
        <lane id=":m50_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="55.20,66.80 55.20,73.20" outlineShape="57.20,66.70 57.20,73.30 55.98,73.31 54.98,73.64 54.20,74.20 53.64,74.98 53.53,75.31 53.20,73.20 53.20,66.80"/>
    </edge>
    <edge id=":m50_c2" function="crossing" crossingEdges="m50_l70 l70_m50">
        <lane id=":m50_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="44.80,73.20 44.80,66.80" outlineShape="42.80,73.30 42.80,66.70 46.80,66.80 46.80,73.20 46.47,75.31 46.36,74.98 45.80,74.20 45.02,73.64 44.02,73.31"/>
    </edge>
    <edge id=":m50_w0" function="walkingarea">
        <lane id=":m50_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="42.80,73.20 42.80,75.20 44.80,77.20 46.80,77.20 46.69,75.98 46.36,74.98 45.80,74.20 45.02,73.64 44.02,73.31"/>
    </edge>
    <edge id=":m50_w1" function="walkingarea">
        <lane id=":m50_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="53.20,77.20 55.20,77.20 57.20,75.20 57.20,73.20 55.98,73.31 54.98,73.64 54.20,74.20 53.64,74.98 53.31,75.98"/>
    </edge>
    <edge id=":m50_w2" function="walkingarea">
        <lane id=":m50_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="53.20,66.80 57.20,66.80 57.20,64.80 42.80,64.80 42.80,66.80 46.80,66.80"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="201.60,194.80 201.18,197.78 199.90,199.90 197.77,201.18 194.80,201.60"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="194.80,198.40 196.38,198.18 197.50,197.50 198.18,196.38 198.40,194.80"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_r130 r130_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,196.80 203.20,196.80" outlineShape="196.70,194.80 203.30,194.80 204.64,198.80 204.91,197.98 205.20,194.80 203.20,194.80 203.20,198.80 196.80,198.80 194.80,196.80 195.41,196.74 195.91,196.58 196.30,196.30 196.58,195.91 196.74,195.41"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="194.80,203.20 194.80,205.20 197.98,204.91 200.58,204.04 202.60,202.60 204.04,200.58 204.91,197.98 205.20,194.80 203.20,194.80 202.97,197.37 202.27,199.47 201.10,201.10 199.47,202.27 197.37,202.97"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="196.80,194.80 194.80,194.80 194.80,196.80 195.41,196.74 195.91,196.58 196.30,196.30 196.58,195.91 196.74,195.41"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,201.60 2.22,201.18 0.10,199.90 -1.17,197.77 -1.60,194.80"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,194.80 1.82,196.38 2.50,197.50 3.62,198.18 5.20,198.40"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_t50 t50_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,196.80 3.20,203.20" outlineShape="5.20,196.70 5.20,203.30 1.20,204.64 2.02,204.91 5.20,205.20 5.20,203.20 1.20,203.20 1.20,196.80 3.20,194.80 3.26,195.41 3.42,195.91 3.70,196.30 4.09,196.58 4.59,196.74"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,194.80 -5.20,194.80 -4.91,197.98 -4.04,200.58 -2.60,202.60 -0.58,204.04 2.02,204.91 5.20,205.20 5.20,203.20 2.63,202.97 0.53,202.27 -1.10,201.10 -2.27,199.47 -2.97,197.37"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,196.80 5.20,194.80 3.20,194.80 3.26,195.41 3.42,195.91 3.70,196.30 4.09,196.58 4.59,196.74"/>
    </edge>
    <edge id=":r130_0" function="internal">
        <lane id=":r130_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="198.40,137.20 198.05,134.75 197.00,133.00 196.80,132.88"/>
    </edge>
    <edge id=":r130_1" function="internal">
        <lane id=":r130_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="198.40,137.20 198.40,122.80"/>
    </edge>
    <edge id=":r130_6" function="internal">
        <lane id=":r130_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="196.80,132.88 195.25,131.95 192.80,131.60"/>
    </edge>
    <edge id=":r130_2" function="internal">
        <lane id=":r130_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="201.60,122.80 201.60,137.20"/>
    </edge>
    <edge id=":r130_3" function="internal">
        <lane id=":r130_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="201.60,122.80 201.05,126.65 200.96,126.80"/>
    </edge>
    <edge id=":r130_7" function="internal">
        <lane id=":r130_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="200.96,126.80 199.40,129.40 196.65,131.05 192.80,131.60"/>
    </edge>
    <edge id=":r130_4" function="internal">
        <lane id=":r130_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="192.80,128.40 195.25,128.05 197.00,127.00 198.05,125.25 198.40,122.80"/>
    </edge>
    <edge id=":r130_5" function="internal">
        <lane id=":r130_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="192.80,128.40 196.65,128.95 199.40,130.60 201.05,133.35 201.60,137.20"/>
    </edge>
    <edge id=":r130_c0" function="crossing" crossingEdges="r130_ne ne_r130">
        <lane id=":r130_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,135.20 196.80,135.20" outlineShape="203.30,137.20 196.70,137.20 192.80,133.20 192.80,135.20 194.80,137.20 196.80,137.20 192.80,133.20 203.20,133.20"/>
    </edge>
    <edge id=":r130_c1" function="crossing" crossingEdges="r130_se se_r130">
        <lane id=":r130_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,124.80 203.20,124.80" outlineShape="196.70,122.80 203.30,122.80 203.20,126.80 192.80,126.80 194.02,126.69 195.02,126.36 195.80,125.80 196.36,125.02 196.69,124.02"/>
    </edge>
    <edge id=":r130_c2" function="crossing" crossingEdges="r130_m150 m150_r130">
        <lane id=":r130_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="194.80,133.20 194.80,126.80" outlineShape="192.80,133.30 192.80,126.70 194.02,126.69 195.02,126.36 195.80,125.80 196.36,125.02 196.47,124.69 196.80,126.80 196.80,133.20 196.47,135.31 196.36,134.98 195.80,134.20 195.02,133.64 194.02,133.31"/>
    </edge>
    <edge id=":r130_w0" function="walkingarea">
        <lane id=":r130_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="192.80,133.20 192.80,135.20 194.80,137.20 196.80,137.20 196.69,135.98 196.36,134.98 195.80,134.20 195.02,133.64 194.02,133.31"/>
    </edge>
    <edge id=":r130_w1" function="walkingarea">
        <lane id=":r130_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="203.20,133.20 203.20,137.20 205.20,137.20 205.20,122.80 203.20,122.80 203.20,126.80"/>
    </edge>
    <edge id=":r130_w2" function="walkingarea">
        <lane id=":r130_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="196.80,122.80 194.80,122.80 192.80,124.80 192.80,126.80 194.02,126.69 195.02,126.36 195.80,125.80 196.36,125.02 196.69,124.02"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="198.40,5.20 198.18,3.62 197.50,2.50 196.38,1.82 194.80,1.60"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="194.80,-1.60 197.78,-1.18 199.90,0.10 201.17,2.22 201.60,5.20"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_r130 r130_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,3.20 196.80,3.20" outlineShape="203.30,5.20 196.70,5.20 194.80,3.20 194.80,5.20 196.80,5.20 196.80,1.20 203.20,1.20 204.64,1.20 204.04,-0.58 202.60,-2.60 200.58,-4.04 197.98,-4.91 194.80,-5.20 194.80,-3.20 197.37,-2.97 199.47,-2.27 201.10,-1.10 202.27,0.53 202.97,2.63"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="194.80,3.20 194.80,5.20 196.80,5.20 196.74,4.59 196.58,4.09 196.30,3.70 195.91,3.42 195.41,3.26"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="203.20,5.20 205.20,5.20 204.91,2.02 204.04,-0.58 202.60,-2.60 200.58,-4.04 197.98,-4.91 194.80,-5.20 194.80,-3.20 197.37,-2.97 199.47,-2.27 201.10,-1.10 202.27,0.53 202.97,2.63"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.18 5.20,-1.60"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.83 2.50,2.50 1.82,3.63 1.60,5.20"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_l70 l70_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.30,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":t100_0" function="internal">
        <lane id=":t100_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="107.20,201.60 92.80,201.60"/>
    </edge>
    <edge id=":t100_1" function="internal">
        <lane id=":t100_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="107.20,201.60 103.35,201.05 103.20,200.96"/>
    </edge>
    <edge id=":t100_6" function="internal">
        <lane id=":t100_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="103.20,200.96 100.60,199.40 98.95,196.65 98.40,192.80"/>
    </edge>
    <edge id=":t100_2" function="internal">
        <lane id=":t100_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="101.60,192.80 101.95,195.25 103.00,197.00 104.75,198.05 107.20,198.40"/>
    </edge>
    <edge id=":t100_3" function="internal">
        <lane id=":t100_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="101.60,192.80 101.05,196.65 99.40,199.40 96.65,201.05 92.80,201.60"/>
    </edge>
    <edge id=":t100_4" function="internal">
        <lane id=":t100_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="92.80,198.40 95.25,198.05 97.00,197.00 97.12,196.80"/>
    </edge>
    <edge id=":t100_5" function="internal">
        <lane id=":t100_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="92.80,198.40 107.20,198.40"/>
    </edge>
    <edge id=":t100_7" function="internal">
        <lane id=":t100_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="97.12,196.80 98.05,195.25 98.40,192.80"/>
    </edge>
    <edge id=":t100_c0" function="crossing" crossingEdges="t100_t150 t150_t100">
        <lane id=":t100_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,196.80 105.20,203.20" outlineShape="107.20,196.70 107.20,203.30 103.20,203.20 103.20,192.80 103.31,194.02 103.64,195.02 104.20,195.80 104.98,196.36 105.98,196.69"/>
    </edge>
    <edge id=":t100_c1" function="crossing" crossingEdges="t100_c130 c130_t100">
        <lane id=":t100_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,194.80 103.20,194.80" outlineShape="96.70,192.80 103.30,192.80 103.31,194.02 103.64,195.02 104.20,195.80 104.98,196.36 105.31,196.47 103.20,196.80 96.80,196.80 94.69,196.47 95.02,196.36 95.80,195.80 96.36,195.02 96.69,194.02"/>
    </edge>
    <edge id=":t100_c2" function="crossing" crossingEdges="t100_t50 t50_t100">
        <lane id=":t100_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,203.20 94.80,196.80" outlineShape="92.80,203.30 92.80,196.70 96.80,192.80 94.80,192.80 92.80,194.80 92.80,196.80 96.80,192.80 96.80,203.20"/>
    </edge>
    <edge id=":t100_w0" function="walkingarea">
        <lane id=":t100_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="96.80,203.20 92.80,203.20 92.80,205.20 107.20,205.20 107.20,203.20 103.20,203.20"/>
    </edge>
    <edge id=":t100_w1" function="walkingarea">
        <lane id=":t100_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,196.80 107.20,194.80 105.20,192.80 103.20,192.80 103.31,194.02 103.64,195.02 104.20,195.80 104.98,196.36 105.98,196.69"/>
    </edge>
    <edge id=":t100_w2" function="walkingarea">
        <lane id=":t100_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,192.80 94.80,192.80 92.80,194.80 92.80,196.80 94.02,196.69 95.02,196.36 95.80,195.80 96.36,195.02 96.69,194.02"/>
    </edge>
    <edge id=":t150_0" function="internal">
        <lane id=":t150_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.20" shape="152.00,201.60 148.00,201.60"/>
    </edge>
    <edge id=":t150_1" function="internal">
        <lane id=":t150_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.20" shape="148.00,198.40 152.00,198.40"/>
    </edge>
    <edge id=":t150_c0" function="crossing" crossingEdges="t150_ne ne_t150">
        <lane id=":t150_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="150.00,196.80 150.00,203.20" outlineShape="152.00,196.70 152.00,203.30 148.00,204.20 148.00,205.20 152.00,205.20 152.00,203.20 148.00,203.20 148.00,196.80"/>
    </edge>
    <edge id=":t150_w0" function="walkingarea">
        <lane id=":t150_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="148.00,203.20 148.00,205.20 152.00,205.20 152.00,203.20 148.00,203.20"/>
    </edge>
    <edge id=":t150_w1" function="walkingarea">
        <lane id=":t150_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="148.00,196.80 152.00,196.80 152.00,194.80 148.00,194.80 148.00,196.80"/>
    </edge>
    <edge id=":t50_0" function="internal">
        <lane id=":t50_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="57.20,201.60 42.80,201.60"/>
    </edge>
    <edge id=":t50_1" function="internal">
        <lane id=":t50_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="57.20,201.60 53.35,201.05 53.20,200.96"/>
    </edge>
    <edge id=":t50_6" function="internal">
        <lane id=":t50_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="53.20,200.96 50.60,199.40 48.95,196.65 48.40,192.80"/>
    </edge>
    <edge id=":t50_2" function="internal">
        <lane id=":t50_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="51.60,192.80 51.95,195.25 53.00,197.00 54.75,198.05 57.20,198.40"/>
    </edge>
    <edge id=":t50_3" function="internal">
        <lane id=":t50_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="51.60,192.80 51.05,196.65 49.40,199.40 46.65,201.05 42.80,201.60"/>
    </edge>
    <edge id=":t50_4" function="internal">
        <lane id=":t50_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="42.80,198.40 45.25,198.05 47.00,197.00 47.12,196.80"/>
    </edge>
    <edge id=":t50_5" function="internal">
        <lane id=":t50_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="42.80,198.40 57.20,198.40"/>
    </edge>
    <edge id=":t50_7" function="internal">
        <lane id=":t50_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="47.12,196.80 48.05,195.25 48.40,192.80"/>
    </edge>
    <edge id=":t50_c0" function="crossing" crossingEdges="t50_t100 t100_t50">
        <lane id=":t50_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="55.20,196.80 55.20,203.20" outlineShape="57.20,196.70 57.20,203.30 53.20,203.20 53.20,192.80 53.31,194.02 53.64,195.02 54.20,195.80 54.98,196.36 55.98,196.69"/>
    </edge>
    <edge id=":t50_c1" function="crossing" crossingEdges="t50_m50 m50_t50">
        <lane id=":t50_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="46.80,194.80 53.20,194.80" outlineShape="46.80,192.80 53.20,192.80 57.20,196.80 57.20,194.80 55.20,192.80 53.20,192.80 57.20,196.80 42.80,196.80 44.02,196.69 45.02,196.36 45.80,195.80 46.36,195.02 46.69,194.02"/>
    </edge>
    <edge id=":t50_c2" function="crossing" crossingEdges="t50_nw nw_t50">
        <lane id=":t50_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="44.80,203.20 44.80,196.80" outlineShape="42.80,203.30 42.80,196.70 46.80,192.80 44.80,192.80 42.80,194.80 42.80,196.80 46.80,192.80 46.80,203.20"/>
    </edge>
    <edge id=":t50_w0" function="walkingarea">
        <lane id=":t50_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="46.80,203.20 42.80,203.20 42.80,205.20 57.20,205.20 57.20,203.20 53.20,203.20"/>
    </edge>
    <edge id=":t50_w1" function="walkingarea">
        <lane id=":t50_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="57.20,196.80 57.20,194.80 55.20,192.80 53.20,192.80 53.31,194.02 53.64,195.02 54.20,195.80 54.98,196.36 55.98,196.69"/>
    </edge>
    <edge id=":t50_w2" function="walkingarea">
        <lane id=":t50_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="46.80,192.80 44.80,192.80 42.80,194.80 42.80,196.80 44.02,196.69 45.02,196.36 45.80,195.80 46.36,195.02 46.69,194.02"/>
    </edge>

    <edge id="b100_b150" from="b100" to="b150" priority="2">
        <lane id="b100_b150_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="107.20,-4.20 142.80,-4.20"/>
        <lane id="b100_b150_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="107.20,-1.60 142.80,-1.60"/>
    </edge>
    <edge id="b100_b50" from="b100" to="b50" priority="2">
        <lane id="b100_b50_0" index="0" allow="pedestrian" speed="8.33" length="40.80" width="2.00" shape="92.80,4.20 52.00,4.20"/>
        <lane id="b100_b50_1" index="1" disallow="pedestrian" speed="8.33" length="40.80" width="3.20" shape="92.80,1.60 52.00,1.60"/>
    </edge>
    <edge id="b100_c70" from="b100" to="c70" priority="2">
        <lane id="b100_c70_0" index="0" allow="pedestrian" speed="8.33" length="55.60" width="2.00" shape="104.20,7.20 104.20,62.80"/>
        <lane id="b100_c70_1" index="1" disallow="pedestrian" speed="8.33" length="55.60" width="3.20" shape="101.60,7.20 101.60,62.80"/>
    </edge>
    <edge id="b150_b100" from="b150" to="b100" priority="2">
        <lane id="b150_b100_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="142.80,4.20 107.20,4.20"/>
        <lane id="b150_b100_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="142.80,1.60 107.20,1.60"/>
    </edge>
    <edge id="b150_m150" from="b150" to="m150" priority="1">
        <lane id="b150_m150_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="154.20,7.20 154.20,122.80"/>
        <lane id="b150_m150_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="151.60,7.20 151.60,122.80"/>
    </edge>
    <edge id="b150_se" from="b150" to="se" priority="2">
        <lane id="b150_se_0" index="0" allow="pedestrian" speed="8.33" length="37.60" width="2.00" shape="157.20,-4.20 194.80,-4.20"/>
        <lane id="b150_se_1" index="1" disallow="pedestrian" speed="8.33" length="37.60" width="3.20" shape="157.20,-1.60 194.80,-1.60"/>
    </edge>
    <edge id="b50_b100" from="b50" to="b100" priority="2">
        <lane id="b50_b100_0" index="0" allow="pedestrian" speed="8.33" length="40.80" width="2.00" shape="52.00,-4.20 92.80,-4.20"/>
        <lane id="b50_b100_1" index="1" disallow="pedestrian" speed="8.33" length="40.80" width="3.20" shape="52.00,-1.60 92.80,-1.60"/>
    </edge>
    <edge id="b50_sw" from="b50" to="sw" priority="2">
        <lane id="b50_sw_0" index="0" allow="pedestrian" speed="8.33" length="42.80" width="2.00" shape="48.00,4.20 5.20,4.20"/>
        <lane id="b50_sw_1" index="1" disallow="pedestrian" speed="8.33" length="42.80" width="3.20" shape="48.00,1.60 5.20,1.60"/>
    </edge>
    <edge id="c130_c70" from="c130" to="c70" priority="2">
        <lane id="c130_c70_0" index="0" allow="pedestrian" speed="8.33" length="45.60" width="2.00" shape="95.80,122.80 95.80,77.20"/>
        <lane id="c130_c70_1" index="1" disallow="pedestrian" speed="8.33" length="45.60" width="3.20" shape="98.40,122.80 98.40,77.20"/>
    </edge>
    <edge id="c130_m150" from="c130" to="m150" priority="1">
        <lane id="c130_m150_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="107.20,125.80 142.80,125.80"/>
        <lane id="c130_m150_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="107.20,128.40 142.80,128.40"/>
    </edge>
    <edge id="c130_t100" from="c130" to="t100" priority="2">
        <lane id="c130_t100_0" index="0" allow="pedestrian" speed="8.33" length="55.60" width="2.00" shape="104.20,137.20 104.20,192.80"/>
        <lane id="c130_t100_1" index="1" disallow="pedestrian" speed="8.33" length="55.60" width="3.20" shape="101.60,137.20 101.60,192.80"/>
    </edge>
    <edge id="c70_b100" from="c70" to="b100" priority="2">
        <lane id="c70_b100_0" index="0" allow="pedestrian" speed="8.33" length="55.60" width="2.00" shape="95.80,62.80 95.80,7.20"/>
        <lane id="c70_b100_1" index="1" disallow="pedestrian" speed="8.33" length="55.60" width="3.20" shape="98.40,62.80 98.40,7.20"/>
    </edge>
    <edge id="c70_c130" from="c70" to="c130" priority="2">
        <lane id="c70_c130_0" index="0" allow="pedestrian" speed="8.33" length="45.60" width="2.00" shape="104.20,77.20 104.20,122.80"/>
        <lane id="c70_c130_1" index="1" disallow="pedestrian" speed="8.33" length="45.60" width="3.20" shape="101.60,77.20 101.60,122.80"/>
    </edge>
    <edge id="c70_m50" from="c70" to="m50" priority="1">
        <lane id="c70_m50_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="92.80,74.20 57.20,74.20"/>
        <lane id="c70_m50_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="92.80,71.60 57.20,71.60"/>
    </edge>
    <edge id="l70_m50" from="l70" to="m50" priority="1">
        <lane id="l70_m50_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="7.20,65.80 42.80,65.80"/>
        <lane id="l70_m50_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="7.20,68.40 42.80,68.40"/>
    </edge>
    <edge id="l70_nw" from="l70" to="nw" priority="2">
        <lane id="l70_nw_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="4.20,77.20 4.20,194.80"/>
        <lane id="l70_nw_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="1.60,77.20 1.60,194.80"/>
    </edge>
    <edge id="l70_sw" from="l70" to="sw" priority="2">
        <lane id="l70_sw_0" index="0" allow="pedestrian" speed="8.33" length="57.60" width="2.00" shape="-4.20,62.80 -4.20,5.20"/>
        <lane id="l70_sw_1" index="1" disallow="pedestrian" speed="8.33" length="57.60" width="3.20" shape="-1.60,62.80 -1.60,5.20"/>
    </edge>
    <edge id="m150_b150" from="m150" to="b150" priority="1">
        <lane id="m150_b150_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="145.80,122.80 145.80,7.20"/>
        <lane id="m150_b150_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="148.40,122.80 148.40,7.20"/>
    </edge>
    <edge id="m150_c130" from="m150" to="c130" priority="1">
        <lane id="m150_c130_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="142.80,134.20 107.20,134.20"/>
        <lane id="m150_c130_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="142.80,131.60 107.20,131.60"/>
    </edge>
    <edge id="m150_r130" from="m150" to="r130" priority="1">
        <lane id="m150_r130_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="157.20,125.80 192.80,125.80"/>
        <lane id="m150_r130_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="157.20,128.40 192.80,128.40"/>
    </edge>
    <edge id="m50_c70" from="m50" to="c70" priority="1">
        <lane id="m50_c70_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="57.20,65.80 92.80,65.80"/>
        <lane id="m50_c70_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="57.20,68.40 92.80,68.40"/>
    </edge>
    <edge id="m50_l70" from="m50" to="l70" priority="1">
        <lane id="m50_l70_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="42.80,74.20 7.20,74.20"/>
        <lane id="m50_l70_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="42.80,71.60 7.20,71.60"/>
    </edge>
    <edge id="m50_t50" from="m50" to="t50" priority="1">
        <lane id="m50_t50_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="54.20,77.20 54.20,192.80"/>
        <lane id="m50_t50_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="51.60,77.20 51.60,192.80"/>
    </edge>
    <edge id="ne_r130" from="ne" to="r130" priority="2">
        <lane id="ne_r130_0" index="0" allow="pedestrian" speed="8.33" length="57.60" width="2.00" shape="195.80,194.80 195.80,137.20"/>
        <lane id="ne_r130_1" index="1" disallow="pedestrian" speed="8.33" length="57.60" width="3.20" shape="198.40,194.80 198.40,137.20"/>
    </edge>
    <edge id="ne_t150" from="ne" to="t150" priority="2">
        <lane id="ne_t150_0" index="0" allow="pedestrian" speed="8.33" length="42.80" width="2.00" shape="194.80,204.20 152.00,204.20"/>
        <lane id="ne_t150_1" index="1" disallow="pedestrian" speed="8.33" length="42.80" width="3.20" shape="194.80,201.60 152.00,201.60"/>
    </edge>
    <edge id="nw_l70" from="nw" to="l70" priority="2">
        <lane id="nw_l70_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="-4.20,194.80 -4.20,77.20"/>
        <lane id="nw_l70_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="-1.60,194.80 -1.60,77.20"/>
    </edge>
    <edge id="nw_t50" from="nw" to="t50" priority="2">
        <lane id="nw_t50_0" index="0" allow="pedestrian" speed="8.33" length="37.60" width="2.00" shape="5.20,195.80 42.80,195.80"/>
        <lane id="nw_t50_1" index="1" disallow="pedestrian" speed="8.33" length="37.60" width="3.20" shape="5.20,198.40 42.80,198.40"/>
    </edge>
    <edge id="r130_m150" from="r130" to="m150" priority="1">
        <lane id="r130_m150_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="192.80,134.20 157.20,134.20"/>
        <lane id="r130_m150_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="192.80,131.60 157.20,131.60"/>
    </edge>
    <edge id="r130_ne" from="r130" to="ne" priority="2">
        <lane id="r130_ne_0" index="0" allow="pedestrian" speed="8.33" length="57.60" width="2.00" shape="204.20,137.20 204.20,194.80"/>
        <lane id="r130_ne_1" index="1" disallow="pedestrian" speed="8.33" length="57.60" width="3.20" shape="201.60,137.20 201.60,194.80"/>
    </edge>
    <edge id="r130_se" from="r130" to="se" priority="2">
        <lane id="r130_se_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="195.80,122.80 195.80,5.20"/>
        <lane id="r130_se_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="198.40,122.80 198.40,5.20"/>
    </edge>
    <edge id="se_b150" from="se" to="b150" priority="2">
        <lane id="se_b150_0" index="0" allow="pedestrian" speed="8.33" length="37.60" width="2.00" shape="194.80,4.20 157.20,4.20"/>
        <lane id="se_b150_1" index="1" disallow="pedestrian" speed="8.33" length="37.60" width="3.20" shape="194.80,1.60 157.20,1.60"/>
    </edge>
    <edge id="se_r130" from="se" to="r130" priority="2">
        <lane id="se_r130_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="204.20,5.20 204.20,122.80"/>
        <lane id="se_r130_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="201.60,5.20 201.60,122.80"/>
    </edge>
    <edge id="sw_b50" from="sw" to="b50" priority="2">
        <lane id="sw_b50_0" index="0" allow="pedestrian" speed="8.33" length="42.80" width="2.00" shape="5.20,-4.20 48.00,-4.20"/>
        <lane id="sw_b50_1" index="1" disallow="pedestrian" speed="8.33" length="42.80" width="3.20" shape="5.20,-1.60 48.00,-1.60"/>
    </edge>
    <edge id="sw_l70" from="sw" to="l70" priority="2">
        <lane id="sw_l70_0" index="0" allow="pedestrian" speed="8.33" length="57.60" width="2.00" shape="4.20,5.20 4.20,62.80"/>
        <lane id="sw_l70_1" index="1" disallow="pedestrian" speed="8.33" length="57.60" width="3.20" shape="1.60,5.20 1.60,62.80"/>
    </edge>
    <edge id="t100_c130" from="t100" to="c130" priority="2">
        <lane id="t100_c130_0" index="0" allow="pedestrian" speed="8.33" length="55.60" width="2.00" shape="95.80,192.80 95.80,137.20"/>
        <lane id="t100_c130_1" index="1" disallow="pedestrian" speed="8.33" length="55.60" width="3.20" shape="98.40,192.80 98.40,137.20"/>
    </edge>
    <edge id="t100_t150" from="t100" to="t150" priority="2">
        <lane id="t100_t150_0" index="0" allow="pedestrian" speed="8.33" length="40.80" width="2.00" shape="107.20,195.80 148.00,195.80"/>
        <lane id="t100_t150_1" index="1" disallow="pedestrian" speed="8.33" length="40.80" width="3.20" shape="107.20,198.40 148.00,198.40"/>
    </edge>
    <edge id="t100_t50" from="t100" to="t50" priority="2">
        <lane id="t100_t50_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="92.80,204.20 57.20,204.20"/>
        <lane id="t100_t50_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="92.80,201.60 57.20,201.60"/>
    </edge>
    <edge id="t150_ne" from="t150" to="ne" priority="2">
        <lane id="t150_ne_0" index="0" allow="pedestrian" speed="8.33" length="42.80" width="2.00" shape="152.00,195.80 194.80,195.80"/>
        <lane id="t150_ne_1" index="1" disallow="pedestrian" speed="8.33" length="42.80" width="3.20" shape="152.00,198.40 194.80,198.40"/>
    </edge>
    <edge id="t150_t100" from="t150" to="t100" priority="2">
        <lane id="t150_t100_0" index="0" allow="pedestrian" speed="8.33" length="40.80" width="2.00" shape="148.00,204.20 107.20,204.20"/>
        <lane id="t150_t100_1" index="1" disallow="pedestrian" speed="8.33" length="40.80" width="3.20" shape="148.00,201.60 107.20,201.60"/>
    </edge>
    <edge id="t50_m50" from="t50" to="m50" priority="1">
        <lane id="t50_m50_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="45.80,192.80 45.80,77.20"/>
        <lane id="t50_m50_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="48.40,192.80 48.40,77.20"/>
    </edge>
    <edge id="t50_nw" from="t50" to="nw" priority="2">
        <lane id="t50_nw_0" index="0" allow="pedestrian" speed="8.33" length="37.60" width="2.00" shape="42.80,204.20 5.20,204.20"/>
        <lane id="t50_nw_1" index="1" disallow="pedestrian" speed="8.33" length="37.60" width="3.20" shape="42.80,201.60 5.20,201.60"/>
    </edge>
    <edge id="t50_t100" from="t50" to="t100" priority="2">
        <lane id="t50_t100_0" index="0" allow="pedestrian" speed="8.33" length="35.60" width="2.00" shape="57.20,195.80 92.80,195.80"/>
        <lane id="t50_t100_1" index="1" disallow="pedestrian" speed="8.33" length="35.60" width="3.20" shape="57.20,198.40 92.80,198.40"/>
    </edge>

    <tlLogic id="c130" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="c70" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="b100" type="priority" x="100.00" y="0.00" incLanes="c70_b100_0 c70_b100_1 b150_b100_0 b150_b100_1 b50_b100_0 b50_b100_1 :b100_w1_0 :b100_w2_0 :b100_w0_0" intLanes=":b100_0_0 :b100_1_0 :b100_6_0 :b100_3_0 :b100_4_0 :b100_7_0 :b100_c0_0 :b100_c1_0 :b100_c2_0" shape="94.80,7.20 105.20,7.20 105.42,6.09 105.70,5.70 106.09,5.42 106.59,5.26 107.20,5.20 107.20,-5.20 92.80,-5.20 92.80,5.20 93.91,5.42 94.30,5.70 94.58,6.09 94.74,6.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="b150" type="priority" x="150.00" y="0.00" incLanes="m150_b150_0 m150_b150_1 se_b150_0 se_b150_1 b100_b150_0 b100_b150_1 :b150_w1_0 :b150_w2_0 :b150_w0_0" intLanes=":b150_0_0 :b150_1_0 :b150_6_0 :b150_3_0 :b150_4_0 :b150_7_0 :b150_c0_0 :b150_c1_0 :b150_c2_0" shape="144.80,7.20 155.20,7.20 155.42,6.09 155.70,5.70 156.09,5.42 156.59,5.26 157.20,5.20 157.20,-5.20 142.80,-5.20 142.80,5.20 143.91,5.42 144.30,5.70 144.58,6.09 144.74,6.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="b50" type="priority" x="50.00" y="0.00" incLanes="b100_b50_0 b100_b50_1 sw_b50_0 sw_b50_1 :b50_w1_0" intLanes=":b50_0_0 :b50_1_0 :b50_c0_0" shape="52.00,5.20 52.00,-5.20 48.00,-5.20 48.00,5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c130" type="traffic_light" x="100.00" y="130.00" incLanes="t100_c130_0 t100_c130_1 m150_c130_0 m150_c130_1 c70_c130_0 c70_c130_1 :c130_w1_0 :c130_w2_0 :c130_w0_0" intLanes=":c130_0_0 :c130_6_0 :c130_7_0 :c130_8_0 :c130_9_0 :c130_5_0 :c130_c0_0 :c130_c1_0 :c130_c2_0" shape="94.80,137.20 105.20,137.20 105.42,136.09 105.70,135.70 106.09,135.42 106.59,135.26 107.20,135.20 107.20,124.80 106.09,124.58 105.70,124.30 105.42,123.91 105.26,123.41 105.20,122.80 94.80,122.80">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c70" type="traffic_light" x="100.00" y="70.00" incLanes="c130_c70_0 c130_c70_1 b100_c70_0 b100_c70_1 m50_c70_0 m50_c70_1 :c70_w1_0 :c70_w2_0 :c70_w0_0" intLanes=":c70_6_0 :c70_1_0 :c70_2_0 :c70_7_0 :c70_8_0 :c70_9_0 :c70_c0_0 :c70_c1_0 :c70_c2_0" shape="94.80,77.20 105.20,77.20 105.20,62.80 94.80,62.80 94.58,63.91 94.30,64.30 93.91,64.58 93.41,64.74 92.80,64.80 92.80,75.20 93.91,75.42 94.30,75.70 94.58,76.09 94.74,76.59">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="l70" type="priority" x="0.00" y="70.00" incLanes="nw_l70_0 nw_l70_1 m50_l70_0 m50_l70_1 sw_l70_0 sw_l70_1 :l70_w1_0 :l70_w2_0 :l70_w0_0" intLanes=":l70_0_0 :l70_6_0 :l70_2_0 :l70_3_0 :l70_7_0 :l70_5_0 :l70_c0_0 :l70_c1_0 :l70_c2_0" shape="-5.20,77.20 5.20,77.20 5.42,76.09 5.70,75.70 6.09,75.42 6.59,75.26 7.20,75.20 7.20,64.80 6.09,64.58 5.70,64.30 5.42,63.91 5.26,63.41 5.20,62.80 -5.20,62.80">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="m150" type="priority" x="150.00" y="130.00" incLanes="r130_m150_0 r130_m150_1 b150_m150_0 b150_m150_1 c130_m150_0 c130_m150_1 :m150_w1_0 :m150_w2_0 :m150_w0_0" intLanes=":m150_0_0 :m150_6_0 :m150_2_0 :m150_3_0 :m150_7_0 :m150_5_0 :m150_c0_0 :m150_c1_0 :m150_c2_0" shape="157.20,135.20 157.20,124.80 156.09,124.58 155.70,124.30 155.42,123.91 155.26,123.41 155.20,122.80 144.80,122.80 144.58,123.91 144.30,124.30 143.91,124.58 143.41,124.74 142.80,124.80 142.80,135.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="m50" type="priority" x="50.00" y="70.00" incLanes="t50_m50_0 t50_m50_1 c70_m50_0 c70_m50_1 l70_m50_0 l70_m50_1 :m50_w1_0 :m50_w2_0 :m50_w0_0" intLanes=":m50_0_0 :m50_1_0 :m50_6_0 :m50_3_0 :m50_4_0 :m50_7_0 :m50_c0_0 :m50_c1_0 :m50_c2_0" shape="44.80,77.20 55.20,77.20 55.42,76.09 55.70,75.70 56.09,75.42 56.59,75.26 57.20,75.20 57.20,64.80 42.80,64.80 42.80,75.20 43.91,75.42 44.30,75.70 44.58,76.09 44.74,76.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="ne" type="priority" x="200.00" y="200.00" incLanes="r130_ne_0 r130_ne_1 t150_ne_0 t150_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="205.20,194.80 194.80,194.80 194.80,205.20 197.98,204.91 200.58,204.04 202.60,202.60 204.04,200.58 204.91,197.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="0.00" y="200.00" incLanes="t50_nw_0 t50_nw_1 l70_nw_0 l70_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="5.20,205.20 5.20,194.80 -5.20,194.80 -4.91,197.98 -4.04,200.58 -2.60,202.60 -0.58,204.04 2.02,204.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="r130" type="priority" x="200.00" y="130.00" incLanes="ne_r130_0 ne_r130_1 se_r130_0 se_r130_1 m150_r130_0 m150_r130_1 :r130_w1_0 :r130_w2_0 :r130_w0_0" intLanes=":r130_6_0 :r130_1_0 :r130_2_0 :r130_7_0 :r130_4_0 :r130_5_0 :r130_c0_0 :r130_c1_0 :r130_c2_0" shape="194.80,137.20 205.20,137.20 205.20,122.80 194.80,122.80 194.58,123.91 194.30,124.30 193.91,124.58 193.41,124.74 192.80,124.80 192.80,135.20 193.91,135.42 194.30,135.70 194.58,136.09 194.74,136.59">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="se" type="priority" x="200.00" y="0.00" incLanes="r130_se_0 r130_se_1 b150_se_0 b150_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="194.80,5.20 205.20,5.20 204.91,2.02 204.04,-0.58 202.60,-2.60 200.58,-4.04 197.98,-4.91 194.80,-5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="l70_sw_0 l70_sw_1 b50_sw_0 b50_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="t100" type="priority" x="100.00" y="200.00" incLanes="t150_t100_0 t150_t100_1 c130_t100_0 c130_t100_1 t50_t100_0 t50_t100_1 :t100_w1_0 :t100_w2_0 :t100_w0_0" intLanes=":t100_0_0 :t100_6_0 :t100_2_0 :t100_3_0 :t100_7_0 :t100_5_0 :t100_c0_0 :t100_c1_0 :t100_c2_0" shape="107.20,205.20 107.20,194.80 106.09,194.58 105.70,194.30 105.42,193.91 105.26,193.41 105.20,192.80 94.80,192.80 94.58,193.91 94.30,194.30 93.91,194.58 93.41,194.74 92.80,194.80 92.80,205.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="t150" type="priority" x="150.00" y="200.00" incLanes="ne_t150_0 ne_t150_1 t100_t150_0 t100_t150_1 :t150_w1_0" intLanes=":t150_0_0 :t150_1_0 :t150_c0_0" shape="152.00,205.20 152.00,194.80 148.00,194.80 148.00,205.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="t50" type="priority" x="50.00" y="200.00" incLanes="t100_t50_0 t100_t50_1 m50_t50_0 m50_t50_1 nw_t50_0 nw_t50_1 :t50_w1_0 :t50_w2_0 :t50_w0_0" intLanes=":t50_0_0 :t50_6_0 :t50_2_0 :t50_3_0 :t50_7_0 :t50_5_0 :t50_c0_0 :t50_c1_0 :t50_c2_0" shape="57.20,205.20 57.20,194.80 56.09,194.58 55.70,194.30 55.42,193.91 55.26,193.41 55.20,192.80 44.80,192.80 44.58,193.91 44.30,194.30 43.91,194.58 43.41,194.74 42.80,194.80 42.80,205.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>

    <junction id=":b100_6_0" type="internal" x="102.88" y="3.20" incLanes=":b100_2_0" intLanes=":b100_5_0 :b100_c0_0 :b100_c1_0"/>
    <junction id=":b100_7_0" type="internal" x="96.80" y="-0.96" incLanes=":b100_5_0 b150_b100_1" intLanes=":b100_1_0 :b100_2_0 :b100_3_0 :b100_c0_0 :b100_c2_0"/>
    <junction id=":b150_6_0" type="internal" x="152.88" y="3.20" incLanes=":b150_2_0" intLanes=":b150_5_0 :b150_c0_0 :b150_c1_0"/>
    <junction id=":b150_7_0" type="internal" x="146.80" y="-0.96" incLanes=":b150_5_0 se_b150_1" intLanes=":b150_1_0 :b150_2_0 :b150_3_0 :b150_c0_0 :b150_c2_0"/>
    <junction id=":c130_6_0" type="internal" x="99.04" y="133.20" incLanes=":c130_1_0 c70_c130_1" intLanes=":c130_3_0 :c130_4_0 :c130_5_0 :c130_c0_0 :c130_c1_0"/>
    <junction id=":c130_7_0" type="internal" x="102.88" y="133.20" incLanes=":c130_2_0" intLanes=":c130_5_0 :c130_c0_0 :c130_c1_0"/>
    <junction id=":c130_8_0" type="internal" x="99.04" y="126.80" incLanes=":c130_3_0" intLanes=":c130_0_0 :c130_1_0 :c130_5_0 :c130_c1_0 :c130_c2_0"/>
    <junction id=":c130_9_0" type="internal" x="103.20" y="127.12" incLanes=":c130_4_0" intLanes=":c130_1_0 :c130_c1_0 :c130_c2_0"/>
    <junction id=":c70_6_0" type="internal" x="96.80" y="72.88" incLanes=":c70_0_0" intLanes=":c70_3_0 :c70_c0_0 :c70_c2_0"/>
    <junction id=":c70_7_0" type="internal" x="100.96" y="66.80" incLanes=":c70_3_0 c130_c70_1" intLanes=":c70_0_0 :c70_1_0 :c70_5_0 :c70_c1_0 :c70_c2_0"/>
    <junction id=":c70_8_0" type="internal" x="97.12" y="66.80" incLanes=":c70_4_0" intLanes=":c70_1_0 :c70_c1_0 :c70_c2_0"/>
    <junction id=":c70_9_0" type="internal" x="100.96" y="73.20" incLanes=":c70_5_0" intLanes=":c70_1_0 :c70_2_0 :c70_3_0 :c70_c0_0 :c70_c2_0"/>
    <junction id=":l70_6_0" type="internal" x="-0.96" y="73.20" incLanes=":l70_1_0 sw_l70_1" intLanes=":l70_3_0 :l70_4_0 :l70_5_0 :l70_c0_0 :l70_c1_0"/>
    <junction id=":l70_7_0" type="internal" x="3.20" y="67.12" incLanes=":l70_4_0" intLanes=":l70_1_0 :l70_c1_0 :l70_c2_0"/>
    <junction id=":m150_6_0" type="internal" x="153.20" y="130.96" incLanes=":m150_1_0 c130_m150_1" intLanes=":m150_3_0 :m150_4_0 :m150_5_0 :m150_c0_0 :m150_c1_0"/>
    <junction id=":m150_7_0" type="internal" x="147.12" y="126.80" incLanes=":m150_4_0" intLanes=":m150_1_0 :m150_c1_0 :m150_c2_0"/>
    <junction id=":m50_6_0" type="internal" x="52.88" y="73.20" incLanes=":m50_2_0" intLanes=":m50_5_0 :m50_c0_0 :m50_c1_0"/>
    <junction id=":m50_7_0" type="internal" x="46.80" y="69.04" incLanes=":m50_5_0 c70_m50_1" intLanes=":m50_1_0 :m50_2_0 :m50_3_0 :m50_c0_0 :m50_c2_0"/>
    <junction id=":r130_6_0" type="internal" x="196.80" y="132.88" incLanes=":r130_0_0" intLanes=":r130_3_0 :r130_c0_0 :r130_c2_0"/>
    <junction id=":r130_7_0" type="internal" x="200.96" y="126.80" incLanes=":r130_3_0 ne_r130_1" intLanes=":r130_0_0 :r130_1_0 :r130_5_0 :r130_c1_0 :r130_c2_0"/>
    <junction id=":t100_6_0" type="internal" x="103.20" y="200.96" incLanes=":t100_1_0 t50_t100_1" intLanes=":t100_3_0 :t100_4_0 :t100_5_0 :t100_c0_0 :t100_c1_0"/>
    <junction id=":t100_7_0" type="internal" x="97.12" y="196.80" incLanes=":t100_4_0" intLanes=":t100_1_0 :t100_c1_0 :t100_c2_0"/>
    <junction id=":t50_6_0" type="internal" x="53.20" y="200.96" incLanes=":t50_1_0 nw_t50_1" intLanes=":t50_3_0 :t50_4_0 :t50_5_0 :t50_c0_0 :t50_c1_0"/>
    <junction id=":t50_7_0" type="internal" x="47.12" y="196.80" incLanes=":t50_4_0" intLanes=":t50_1_0 :t50_c1_0 :t50_c2_0"/>

    <connection from="b100_b150" to="b150_se" fromLane="1" toLane="1" via=":b150_4_0" dir="s" state="M"/>
    <connection from="b100_b150" to="b150_m150" fromLane="1" toLane="1" via=":b150_5_0" dir="l" state="m"/>
    <connection from="b100_b50" to="b50_sw" fromLane="1" toLane="1" via=":b50_0_0" dir="s" state="M"/>
    <connection from="b100_c70" to="c70_c130" fromLane="1" toLane="1" via=":c70_2_0" tl="c70" linkIndex="2" dir="s" state="o"/>
    <connection from="b100_c70" to="c70_m50" fromLane="1" toLane="1" via=":c70_3_0" tl="c70" linkIndex="3" dir="l" state="o"/>
    <connection from="b150_b100" to="b100_c70" fromLane="1" toLane="1" via=":b100_2_0" dir="r" state="m"/>
    <connection from="b150_b100" to="b100_b50" fromLane="1" toLane="1" via=":b100_3_0" dir="s" state="M"/>
    <connection from="b150_m150" to="m150_r130" fromLane="1" toLane="1" via=":m150_2_0" dir="r" state="m"/>
    <connection from="b150_m150" to="m150_c130" fromLane="1" toLane="1" via=":m150_3_0" dir="l" state="m"/>
    <connection from="b150_se" to="se_r130" fromLane="1" toLane="1" via=":se_1_0" dir="l" state="m"/>
    <connection from="b50_b100" to="b100_b150" fromLane="1" toLane="1" via=":b100_4_0" dir="s" state="M"/>
    <connection from="b50_b100" to="b100_c70" fromLane="1" toLane="1" via=":b100_5_0" dir="l" state="m"/>
    <connection from="b50_sw" to="sw_l70" fromLane="1" toLane="1" via=":sw_1_0" dir="r" state="m"/>
    <connection from="c130_c70" to="c70_m50" fromLane="1" toLane="1" via=":c70_0_0" tl="c70" linkIndex="0" dir="r" state="o"/>
    <connection from="c130_c70" to="c70_b100" fromLane="1" toLane="1" via=":c70_1_0" tl="c70" linkIndex="1" dir="s" state="o"/>
    <connection from="c130_m150" to="m150_b150" fromLane="1" toLane="1" via=":m150_4_0" dir="r" state="m"/>
    <connection from="c130_m150" to="m150_r130" fromLane="1" toLane="1" via=":m150_5_0" dir="s" state="M"/>
    <connection from="c130_t100" to="t100_t150" fromLane="1" toLane="1" via=":t100_2_0" dir="r" state="m"/>
    <connection from="c130_t100" to="t100_t50" fromLane="1" toLane="1" via=":t100_3_0" dir="l" state="m"/>
    <connection from="c70_b100" to="b100_b50" fromLane="1" toLane="1" via=":b100_0_0" dir="r" state="m"/>
    <connection from="c70_b100" to="b100_b150" fromLane="1" toLane="1" via=":b100_1_0" dir="l" state="m"/>
    <connection from="c70_c130" to="c130_m150" fromLane="1" toLane="1" via=":c130_4_0" tl="c130" linkIndex="4" dir="r" state="o"/>
    <connection from="c70_c130" to="c130_t100" fromLane="1" toLane="1" via=":c130_5_0" tl="c130" linkIndex="5" dir="s" state="o"/>
    <connection from="c70_m50" to="m50_t50" fromLane="1" toLane="1" via=":m50_2_0" dir="r" state="m"/>
    <connection from="c70_m50" to="m50_l70" fromLane="1" toLane="1" via=":m50_3_0" dir="s" state="M"/>
    <connection from="l70_m50" to="m50_c70" fromLane="1" toLane="1" via=":m50_4_0" dir="s" state="M"/>
    <connection from="l70_m50" to="m50_t50" fromLane="1" toLane="1" via=":m50_5_0" dir="l" state="m"/>
    <connection from="l70_nw" to="nw_t50" fromLane="1" toLane="1" via=":nw_1_0" dir="r" state="m"/>
    <connection from="l70_sw" to="sw_b50" fromLane="1" toLane="1" via=":sw_0_0" dir="l" state="M"/>
    <connection from="m150_b150" to="b150_b100" fromLane="1" toLane="1" via=":b150_0_0" dir="r" state="m"/>
    <connection from="m150_b150" to="b150_se" fromLane="1" toLane="1" via=":b150_1_0" dir="l" state="m"/>
    <connection from="m150_c130" to="c130_t100" fromLane="1" toLane="1" via=":c130_2_0" tl="c130" linkIndex="2" dir="r" state="o"/>
    <connection from="m150_c130" to="c130_c70" fromLane="1" toLane="1" via=":c130_3_0" tl="c130" linkIndex="3" dir="l" state="o"/>
    <connection from="m150_r130" to="r130_se" fromLane="1" toLane="1" via=":r130_4_0" dir="r" state="m"/>
    <connection from="m150_r130" to="r130_ne" fromLane="1" toLane="1" via=":r130_5_0" dir="l" state="m"/>
    <connection from="m50_c70" to="c70_b100" fromLane="1" toLane="1" via=":c70_4_0" tl="c70" linkIndex="4" dir="r" state="o"/>
    <connection from="m50_c70" to="c70_c130" fromLane="1" toLane="1" via=":c70_5_0" tl="c70" linkIndex="5" dir="l" state="o"/>
    <connection from="m50_l70" to="l70_nw" fromLane="1" toLane="1" via=":l70_2_0" dir="r" state="m"/>
    <connection from="m50_l70" to="l70_sw" fromLane="1" toLane="1" via=":l70_3_0" dir="l" state="m"/>
    <connection from="m50_t50" to="t50_t100" fromLane="1" toLane="1" via=":t50_2_0" dir="r" state="m"/>
    <connection from="m50_t50" to="t50_nw" fromLane="1" toLane="1" via=":t50_3_0" dir="l" state="m"/>
    <connection from="ne_r130" to="r130_m150" fromLane="1" toLane="1" via=":r130_0_0" dir="r" state="m"/>
    <connection from="ne_r130" to="r130_se" fromLane="1" toLane="1" via=":r130_1_0" dir="s" state="M"/>
    <connection from="ne_t150" to="t150_t100" fromLane="1" toLane="1" via=":t150_0_0" dir="s" state="M"/>
    <connection from="nw_l70" to="l70_sw" fromLane="1" toLane="1" via=":l70_0_0" dir="s" state="M"/>
    <connection from="nw_l70" to="l70_m50" fromLane="1" toLane="1" via=":l70_1_0" dir="l" state="m"/>
    <connection from="nw_t50" to="t50_m50" fromLane="1" toLane="1" via=":t50_4_0" dir="r" state="m"/>
    <connection from="nw_t50" to="t50_t100" fromLane="1" toLane="1" via=":t50_5_0" dir="s" state="M"/>
    <connection from="r130_m150" to="m150_c130" fromLane="1" toLane="1" via=":m150_0_0" dir="s" state="M"/>
    <connection from="r130_m150" to="m150_b150" fromLane="1" toLane="1" via=":m150_1_0" dir="l" state="m"/>
    <connection from="r130_ne" to="ne_t150" fromLane="1" toLane="1" via=":ne_0_0" dir="l" state="M"/>
    <connection from="r130_se" to="se_b150" fromLane="1" toLane="1" via=":se_0_0" dir="r" state="M"/>
    <connection from="se_b150" to="b150_m150" fromLane="1" toLane="1" via=":b150_2_0" dir="r" state="m"/>
    <connection from="se_b150" to="b150_b100" fromLane="1" toLane="1" via=":b150_3_0" dir="s" state="M"/>
    <connection from="se_r130" to="r130_ne" fromLane="1" toLane="1" via=":r130_2_0" dir="s" state="M"/>
    <connection from="se_r130" to="r130_m150" fromLane="1" toLane="1" via=":r130_3_0" dir="l" state="m"/>
    <connection from="sw_b50" to="b50_b100" fromLane="1" toLane="1" via=":b50_1_0" dir="s" state="M"/>
    <connection from="sw_l70" to="l70_m50" fromLane="1" toLane="1" via=":l70_4_0" dir="r" state="m"/>
    <connection from="sw_l70" to="l70_nw" fromLane="1" toLane="1" via=":l70_5_0" dir="s" state="M"/>
    <connection from="t100_c130" to="c130_c70" fromLane="1" toLane="1" via=":c130_0_0" tl="c130" linkIndex="0" dir="s" state="o"/>
    <connection from="t100_c130" to="c130_m150" fromLane="1" toLane="1" via=":c130_1_0" tl="c130" linkIndex="1" dir="l" state="o"/>
    <connection from="t100_t150" to="t150_ne" fromLane="1" toLane="1" via=":t150_1_0" dir="s" state="M"/>
    <connection from="t100_t50" to="t50_nw" fromLane="1" toLane="1" via=":t50_0_0" dir="s" state="M"/>
    <connection from="t100_t50" to="t50_m50" fromLane="1" toLane="1" via=":t50_1_0" dir="l" state="m"/>
    <connection from="t150_ne" to="ne_r130" fromLane="1" toLane="1" via=":ne_1_0" dir="r" state="m"/>
    <connection from="t150_t100" to="t100_t50" fromLane="1" toLane="1" via=":t100_0_0" dir="s" state="M"/>
    <connection from="t150_t100" to="t100_c130" fromLane="1" toLane="1" via=":t100_1_0" dir="l" state="m"/>
    <connection from="t50_m50" to="m50_l70" fromLane="1" toLane="1" via=":m50_0_0" dir="r" state="m"/>
    <connection from="t50_m50" to="m50_c70" fromLane="1" toLane="1" via=":m50_1_0" dir="l" state="m"/>
    <connection from="t50_nw" to="nw_l70" fromLane="1" toLane="1" via=":nw_0_0" dir="l" state="M"/>
    <connection from="t50_t100" to="t100_c130" fromLane="1" toLane="1" via=":t100_4_0" dir="r" state="m"/>
    <connection from="t50_t100" to="t100_t150" fromLane="1" toLane="1" via=":t100_5_0" dir="s" state="M"/>

    <connection from=":b100_0" to="b100_b50" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b100_1" to="b100_b150" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b100_2" to="b100_c70" fromLane="0" toLane="1" via=":b100_6_0" dir="r" state="m"/>
    <connection from=":b100_6" to="b100_c70" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b100_3" to="b100_b50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b100_4" to="b100_b150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b100_5" to="b100_c70" fromLane="0" toLane="1" via=":b100_7_0" dir="l" state="m"/>
    <connection from=":b100_7" to="b100_c70" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b150_0" to="b150_b100" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b150_1" to="b150_se" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b150_2" to="b150_m150" fromLane="0" toLane="1" via=":b150_6_0" dir="r" state="m"/>
    <connection from=":b150_6" to="b150_m150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b150_3" to="b150_b100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b150_4" to="b150_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b150_5" to="b150_m150" fromLane="0" toLane="1" via=":b150_7_0" dir="l" state="m"/>
    <connection from=":b150_7" to="b150_m150" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b50_0" to="b50_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b50_1" to="b50_b100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c130_0" to="c130_c70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c130_1" to="c130_m150" fromLane="0" toLane="1" via=":c130_6_0" dir="l" state="m"/>
    <connection from=":c130_6" to="c130_m150" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c130_2" to="c130_t100" fromLane="0" toLane="1" via=":c130_7_0" dir="r" state="m"/>
    <connection from=":c130_7" to="c130_t100" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c130_3" to="c130_c70" fromLane="0" toLane="1" via=":c130_8_0" dir="l" state="m"/>
    <connection from=":c130_8" to="c130_c70" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c130_4" to="c130_m150" fromLane="0" toLane="1" via=":c130_9_0" dir="r" state="m"/>
    <connection from=":c130_9" to="c130_m150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c130_5" to="c130_t100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c70_0" to="c70_m50" fromLane="0" toLane="1" via=":c70_6_0" dir="r" state="m"/>
    <connection from=":c70_6" to="c70_m50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c70_1" to="c70_b100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c70_2" to="c70_c130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c70_3" to="c70_m50" fromLane="0" toLane="1" via=":c70_7_0" dir="l" state="m"/>
    <connection from=":c70_7" to="c70_m50" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c70_4" to="c70_b100" fromLane="0" toLane="1" via=":c70_8_0" dir="r" state="m"/>
    <connection from=":c70_8" to="c70_b100" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c70_5" to="c70_c130" fromLane="0" toLane="1" via=":c70_9_0" dir="l" state="m"/>
    <connection from=":c70_9" to="c70_c130" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l70_0" to="l70_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l70_1" to="l70_m50" fromLane="0" toLane="1" via=":l70_6_0" dir="l" state="m"/>
    <connection from=":l70_6" to="l70_m50" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l70_2" to="l70_nw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":l70_3" to="l70_sw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":l70_4" to="l70_m50" fromLane="0" toLane="1" via=":l70_7_0" dir="r" state="m"/>
    <connection from=":l70_7" to="l70_m50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l70_5" to="l70_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m150_0" to="m150_c130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m150_1" to="m150_b150" fromLane="0" toLane="1" via=":m150_6_0" dir="l" state="m"/>
    <connection from=":m150_6" to="m150_b150" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m150_2" to="m150_r130" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m150_3" to="m150_c130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m150_4" to="m150_b150" fromLane="0" toLane="1" via=":m150_7_0" dir="r" state="m"/>
    <connection from=":m150_7" to="m150_b150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m150_5" to="m150_r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m50_0" to="m50_l70" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m50_1" to="m50_c70" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m50_2" to="m50_t50" fromLane="0" toLane="1" via=":m50_6_0" dir="r" state="m"/>
    <connection from=":m50_6" to="m50_t50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m50_3" to="m50_l70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m50_4" to="m50_c70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m50_5" to="m50_t50" fromLane="0" toLane="1" via=":m50_7_0" dir="l" state="m"/>
    <connection from=":m50_7" to="m50_t50" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":ne_0" to="ne_t150" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ne_1" to="ne_r130" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nw_0" to="nw_l70" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nw_1" to="nw_t50" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":r130_0" to="r130_m150" fromLane="0" toLane="1" via=":r130_6_0" dir="r" state="m"/>
    <connection from=":r130_6" to="r130_m150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r130_1" to="r130_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r130_2" to="r130_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r130_3" to="r130_m150" fromLane="0" toLane="1" via=":r130_7_0" dir="l" state="m"/>
    <connection from=":r130_7" to="r130_m150" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r130_4" to="r130_se" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":r130_5" to="r130_ne" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":se_0" to="se_b150" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":se_1" to="se_r130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_b50" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_1" to="sw_l70" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t100_0" to="t100_t50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t100_1" to="t100_c130" fromLane="0" toLane="1" via=":t100_6_0" dir="l" state="m"/>
    <connection from=":t100_6" to="t100_c130" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t100_2" to="t100_t150" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t100_3" to="t100_t50" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t100_4" to="t100_c130" fromLane="0" toLane="1" via=":t100_7_0" dir="r" state="m"/>
    <connection from=":t100_7" to="t100_c130" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t100_5" to="t100_t150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t150_0" to="t150_t100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t150_1" to="t150_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t50_0" to="t50_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t50_1" to="t50_m50" fromLane="0" toLane="1" via=":t50_6_0" dir="l" state="m"/>
    <connection from=":t50_6" to="t50_m50" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t50_2" to="t50_t100" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t50_3" to="t50_nw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t50_4" to="t50_m50" fromLane="0" toLane="1" via=":t50_7_0" dir="r" state="m"/>
    <connection from=":t50_7" to="t50_m50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t50_5" to="t50_t100" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":b100_c0" to=":b100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_c1" to=":b100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_c2" to=":b100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_w0" to=":b100_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b100_w0" to="b100_b50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c70_b100" to=":b100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_w1" to=":b100_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b100_w1" to="b100_c70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b150_b100" to=":b100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_w2" to=":b100_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b100_w2" to="b100_b150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b50_b100" to=":b100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_c0" to=":b150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_c1" to=":b150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_c2" to=":b150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_w0" to=":b150_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b150_w0" to="b150_b100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m150_b150" to=":b150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_w1" to=":b150_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b150_w1" to="b150_m150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_b150" to=":b150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_w2" to=":b150_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b150_w2" to="b150_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b100_b150" to=":b150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b50_c0" to=":b50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b50_w0" to="b50_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b100_b50" to=":b50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b50_w1" to=":b50_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b50_w1" to="b50_b100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_b50" to=":b50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c130_c0" to=":c130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c130_c1" to=":c130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c130_c2" to=":c130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c130_w0" to=":c130_c2" fromLane="0" toLane="0" tl="c130" linkIndex="8" dir="s" state="M"/>
    <connection from=":c130_w0" to="c130_c70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t100_c130" to=":c130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c130_w1" to=":c130_c0" fromLane="0" toLane="0" tl="c130" linkIndex="6" dir="s" state="M"/>
    <connection from=":c130_w1" to="c130_t100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m150_c130" to=":c130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c130_w2" to=":c130_c1" fromLane="0" toLane="0" tl="c130" linkIndex="7" dir="s" state="M"/>
    <connection from=":c130_w2" to="c130_m150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c70_c130" to=":c130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c70_c0" to=":c70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c70_c1" to=":c70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c70_c2" to=":c70_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c70_w0" to=":c70_c2" fromLane="0" toLane="0" tl="c70" linkIndex="8" dir="s" state="M"/>
    <connection from=":c70_w0" to="c70_m50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c130_c70" to=":c70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c70_w1" to=":c70_c0" fromLane="0" toLane="0" tl="c70" linkIndex="6" dir="s" state="M"/>
    <connection from=":c70_w1" to="c70_c130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b100_c70" to=":c70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c70_w2" to=":c70_c1" fromLane="0" toLane="0" tl="c70" linkIndex="7" dir="s" state="M"/>
    <connection from=":c70_w2" to="c70_b100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m50_c70" to=":c70_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_c0" to=":l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_c1" to=":l70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_c2" to=":l70_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_w0" to=":l70_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l70_w0" to="l70_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_l70" to=":l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_w1" to=":l70_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l70_w1" to="l70_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m50_l70" to=":l70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_w2" to=":l70_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l70_w2" to="l70_m50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_l70" to=":l70_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m150_c0" to=":m150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m150_c1" to=":m150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m150_c2" to=":m150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m150_w0" to=":m150_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m150_w0" to="m150_c130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130_m150" to=":m150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m150_w1" to=":m150_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m150_w1" to="m150_r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b150_m150" to=":m150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m150_w2" to=":m150_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m150_w2" to="m150_b150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c130_m150" to=":m150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m50_c0" to=":m50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m50_c1" to=":m50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m50_c2" to=":m50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m50_w0" to=":m50_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m50_w0" to="m50_l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t50_m50" to=":m50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m50_w1" to=":m50_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m50_w1" to="m50_t50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c70_m50" to=":m50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m50_w2" to=":m50_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m50_w2" to="m50_c70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l70_m50" to=":m50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_c0" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w0" to="ne_t150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130_ne" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w1" to=":ne_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ne_w1" to="ne_r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t150_ne" to=":ne_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_c0" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w0" to="nw_l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t50_nw" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w1" to=":nw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw_w1" to="nw_t50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l70_nw" to=":nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_c0" to=":r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_c1" to=":r130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_c2" to=":r130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_w0" to=":r130_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r130_w0" to="r130_m150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_r130" to=":r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_w1" to=":r130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r130_w1" to="r130_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_r130" to=":r130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_w2" to=":r130_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r130_w2" to="r130_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m150_r130" to=":r130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c0" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w0" to="se_b150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se_w1" to="se_r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b150_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to="sw_b50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l70_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b50_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_c0" to=":t100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_c1" to=":t100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_c2" to=":t100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_w0" to=":t100_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t100_w0" to="t100_t50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t150_t100" to=":t100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_w1" to=":t100_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t100_w1" to="t100_t150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c130_t100" to=":t100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_w2" to=":t100_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t100_w2" to="t100_c130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t50_t100" to=":t100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t150_c0" to=":t150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t150_w0" to="t150_t100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_t150" to=":t150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t150_w1" to=":t150_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t150_w1" to="t150_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t100_t150" to=":t150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_c0" to=":t50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_c1" to=":t50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_c2" to=":t50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_w0" to=":t50_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t50_w0" to="t50_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t100_t50" to=":t50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_w1" to=":t50_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t50_w1" to="t50_t100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m50_t50" to=":t50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_w2" to=":t50_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t50_w2" to="t50_m50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_t50" to=":t50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
