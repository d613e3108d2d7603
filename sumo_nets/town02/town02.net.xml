<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":b100_0" function="internal">
        <lane id=":b100_0_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="98.25,12.50 97.58,7.80 95.56,4.44 92.20,2.42 87.50,1.75"/>
    </edge>
    <edge id=":b100_1" function="internal">
        <lane id=":b100_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="98.25,12.50 99.14,6.27 101.81,1.81 106.27,-0.86 112.50,-1.75"/>
    </edge>
    <edge id=":b100_2" function="internal">
        <lane id=":b100_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="112.50,1.75 107.80,2.42 104.44,4.44 102.42,7.80 102.32,8.50"/>
    </edge>
    <edge id=":b100_3" function="internal">
        <lane id=":b100_3_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="112.50,1.75 87.50,1.75"/>
    </edge>
    <edge id=":b100_6" function="internal">
        <lane id=":b100_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="102.32,8.50 101.75,12.50"/>
    </edge>
    <edge id=":b100_4" function="internal">
        <lane id=":b100_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="87.50,-1.75 112.50,-1.75"/>
    </edge>
    <edge id=":b100_5" function="internal">
        <lane id=":b100_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="87.50,-1.75 93.51,-0.89"/>
    </edge>
    <edge id=":b100_7" function="internal">
        <lane id=":b100_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="93.51,-0.89 93.73,-0.86 98.19,1.81 100.86,6.27 101.75,12.50"/>
    </edge>
    <edge id=":b100_c0" function="crossing" crossingEdges="b100_c70 c70_b100">
        <lane id=":b100_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,10.50 96.50,10.50" outlineShape="103.60,12.50 96.40,12.50 96.25,9.75 95.83,8.50 104.17,8.50 103.75,9.75"/>
    </edge>
    <edge id=":b100_c1" function="crossing" crossingEdges="b100_b150 b150_b100">
        <lane id=":b100_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="110.50,-3.50 110.50,3.50" outlineShape="112.50,-3.50 112.50,3.50 109.75,3.75 108.50,4.17 108.50,-3.50"/>
    </edge>
    <edge id=":b100_c2" function="crossing" crossingEdges="b100_b50 b50_b100">
        <lane id=":b100_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="89.50,3.50 89.50,-3.50" outlineShape="87.50,3.50 87.50,-3.50 91.50,-3.50 91.50,4.17 90.25,3.75"/>
    </edge>
    <edge id=":b100_w0" function="walkingarea">
        <lane id=":b100_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="87.50,3.50 87.50,5.50 94.50,12.50 96.50,12.50 96.25,9.75 95.50,7.50 94.25,5.75 92.50,4.50 90.25,3.75"/>
    </edge>
    <edge id=":b100_w1" function="walkingarea">
        <lane id=":b100_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="103.50,12.50 105.50,12.50 112.50,5.50 112.50,3.50 109.75,3.75 107.50,4.50 105.75,5.75 104.50,7.50 103.75,9.75"/>
    </edge>
    <edge id=":b100_w2" function="walkingarea">
        <lane id=":b100_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="108.50,-3.50 112.50,-3.50 112.50,-5.50 87.50,-5.50 87.50,-3.50 91.50,-3.50"/>
    </edge>
    <edge id=":b150_0" function="internal">
        <lane id=":b150_0_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="148.25,12.50 147.58,7.80 145.56,4.44 142.20,2.42 137.50,1.75"/>
    </edge>
    <edge id=":b150_1" function="internal">
        <lane id=":b150_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="148.25,12.50 149.14,6.27 151.81,1.81 156.27,-0.86 162.50,-1.75"/>
    </edge>
    <edge id=":b150_2" function="internal">
        <lane id=":b150_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="162.50,1.75 157.80,2.42 154.44,4.44 152.42,7.80 152.32,8.50"/>
    </edge>
    <edge id=":b150_3" function="internal">
        <lane id=":b150_3_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="162.50,1.75 137.50,1.75"/>
    </edge>
    <edge id=":b150_6" function="internal">
        <lane id=":b150_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="152.32,8.50 151.75,12.50"/>
    </edge>
    <edge id=":b150_4" function="internal">
        <lane id=":b150_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="137.50,-1.75 162.50,-1.75"/>
    </edge>
    <edge id=":b150_5" function="internal">
        <lane id=":b150_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="137.50,-1.75 143.51,-0.89"/>
    </edge>
    <edge id=":b150_7" function="internal">
        <lane id=":b150_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="143.51,-0.89 143.73,-0.86 148.19,1.81 150.86,6.27 151.75,12.50"/>
    </edge>
    <edge id=":b150_c0" function="crossing" crossingEdges="b150_m150 m150_b150">
        <lane id=":b150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="153.50,10.50 146.50,10.50" outlineShape="153.60,12.50 146.40,12.50 146.25,9.75 145.83,8.50 154.17,8.50 153.75,9.75"/>
    </edge>
    <edge id=":b150_c1" function="crossing" crossingEdges="b150_se se_b150">
        <lane id=":b150_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="160.50,-3.50 160.50,3.50" outlineShape="162.50,-3.50 162.50,3.50 159.75,3.75 158.50,4.17 158.50,-3.50"/>
    </edge>
    <edge id=":b150_c2" function="crossing" crossingEdges="b150_b100 b100_b150">
        <lane id=":b150_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="139.50,3.50 139.50,-3.50" outlineShape="137.50,3.50 137.50,-3.50 141.50,-3.50 141.50,4.17 140.25,3.75"/>
    </edge>
    <edge id=":b150_w0" function="walkingarea">
        <lane id=":b150_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="137.50,3.50 137.50,5.50 144.50,12.50 146.50,12.50 146.25,9.75 145.50,7.50 144.25,5.75 142.50,4.50 140.25,3.75"/>
    </edge>
    <edge id=":b150_w1" function="walkingarea">
        <lane id=":b150_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="153.50,12.50 155.50,12.50 162.50,5.50 162.50,3.50 159.75,3.75 157.50,4.50 155.75,5.75 154.50,7.50 153.75,9.75"/>
    </edge>
    <edge id=":b150_w2" function="walkingarea">
        <lane id=":b150_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="158.50,-3.50 162.50,-3.50 162.50,-5.50 137.50,-5.50 137.50,-3.50 141.50,-3.50"/>
    </edge>
    <edge id=":b50_0" function="internal">
        <lane id=":b50_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.50" shape="52.00,1.75 48.00,1.75"/>
    </edge>
    <edge id=":b50_1" function="internal">
        <lane id=":b50_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.50" shape="48.00,-1.75 52.00,-1.75"/>
    </edge>
    <edge id=":b50_c0" function="crossing" crossingEdges="b50_b100 b100_b50">
        <lane id=":b50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="50.00,-3.50 50.00,3.50" outlineShape="52.00,-3.50 52.00,3.50 48.00,4.50 48.00,5.50 52.00,5.50 52.00,3.50 48.00,3.50 48.00,-3.50"/>
    </edge>
    <edge id=":b50_w0" function="walkingarea">
        <lane id=":b50_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="48.00,3.50 48.00,5.50 52.00,5.50 52.00,3.50 48.00,3.50"/>
    </edge>
    <edge id=":b50_w1" function="walkingarea">
        <lane id=":b50_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="48.00,-3.50 52.00,-3.50 52.00,-5.50 48.00,-5.50 48.00,-3.50"/>
    </edge>
    <edge id=":c130_0" function="internal">
        <lane id=":c130_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="98.25,142.50 98.25,117.50"/>
    </edge>
    <edge id=":c130_1" function="internal">
        <lane id=":c130_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="98.25,142.50 99.11,136.49"/>
    </edge>
    <edge id=":c130_6" function="internal">
        <lane id=":c130_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="99.11,136.49 99.14,136.27 101.81,131.81 106.27,129.14 112.50,128.25"/>
    </edge>
    <edge id=":c130_2" function="internal">
        <lane id=":c130_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="112.50,131.75 107.80,132.42 104.44,134.44 102.42,137.80 102.32,138.50"/>
    </edge>
    <edge id=":c130_3" function="internal">
        <lane id=":c130_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.94" width="3.50" shape="112.50,131.75 106.27,130.86 101.81,128.19 99.14,123.73 98.82,121.50"/>
    </edge>
    <edge id=":c130_7" function="internal">
        <lane id=":c130_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="102.32,138.50 101.75,142.50"/>
    </edge>
    <edge id=":c130_8" function="internal">
        <lane id=":c130_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="98.82,121.50 98.25,117.50"/>
    </edge>
    <edge id=":c130_4" function="internal">
        <lane id=":c130_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="101.75,117.50 102.42,122.20 104.44,125.56 107.80,127.58 108.50,127.68"/>
    </edge>
    <edge id=":c130_5" function="internal">
        <lane id=":c130_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="101.75,117.50 101.75,142.50"/>
    </edge>
    <edge id=":c130_9" function="internal">
        <lane id=":c130_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="108.50,127.68 112.50,128.25"/>
    </edge>
    <edge id=":c130_c0" function="crossing" crossingEdges="c130_t100 t100_c130">
        <lane id=":c130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,140.50 96.50,140.50" outlineShape="103.60,142.50 96.40,142.50 96.50,138.50 104.17,138.50 103.75,139.75"/>
    </edge>
    <edge id=":c130_c1" function="crossing" crossingEdges="c130_m150 m150_c130">
        <lane id=":c130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="110.50,126.50 110.50,133.50" outlineShape="112.50,126.40 112.50,133.60 109.75,133.75 108.50,134.17 108.50,125.83 109.75,126.25"/>
    </edge>
    <edge id=":c130_c2" function="crossing" crossingEdges="c130_c70 c70_c130">
        <lane id=":c130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,119.50 103.50,119.50" outlineShape="96.40,117.50 103.60,117.50 103.75,120.25 104.17,121.50 96.50,121.50"/>
    </edge>
    <edge id=":c130_w0" function="walkingarea">
        <lane id=":c130_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="96.50,121.50 96.50,117.50 94.50,117.50 94.50,142.50 96.50,142.50 96.50,138.50"/>
    </edge>
    <edge id=":c130_w1" function="walkingarea">
        <lane id=":c130_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="103.50,142.50 105.50,142.50 112.50,135.50 112.50,133.50 109.75,133.75 107.50,134.50 105.75,135.75 104.50,137.50 103.75,139.75"/>
    </edge>
    <edge id=":c130_w2" function="walkingarea">
        <lane id=":c130_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="112.50,126.50 112.50,124.50 105.50,117.50 103.50,117.50 103.75,120.25 104.50,122.50 105.75,124.25 107.50,125.50 109.75,126.25"/>
    </edge>
    <edge id=":c70_0" function="internal">
        <lane id=":c70_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="98.25,82.50 97.58,77.80 95.56,74.44 92.20,72.42 91.50,72.32"/>
    </edge>
    <edge id=":c70_1" function="internal">
        <lane id=":c70_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="98.25,82.50 98.25,57.50"/>
    </edge>
    <edge id=":c70_6" function="internal">
        <lane id=":c70_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="91.50,72.32 87.50,71.75"/>
    </edge>
    <edge id=":c70_2" function="internal">
        <lane id=":c70_2_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="101.75,57.50 101.75,82.50"/>
    </edge>
    <edge id=":c70_3" function="internal">
        <lane id=":c70_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="101.75,57.50 100.89,63.51"/>
    </edge>
    <edge id=":c70_7" function="internal">
        <lane id=":c70_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="100.89,63.51 100.86,63.73 98.19,68.19 93.73,70.86 87.50,71.75"/>
    </edge>
    <edge id=":c70_4" function="internal">
        <lane id=":c70_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="87.50,68.25 92.20,67.58 95.56,65.56 97.58,62.20 97.68,61.50"/>
    </edge>
    <edge id=":c70_5" function="internal">
        <lane id=":c70_5_0" index="0" disallow="pedestrian" speed="8.33" length="18.94" width="3.50" shape="87.50,68.25 93.73,69.14 98.19,71.81 100.86,76.27 101.18,78.50"/>
    </edge>
    <edge id=":c70_8" function="internal">
        <lane id=":c70_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="97.68,61.50 98.25,57.50"/>
    </edge>
    <edge id=":c70_9" function="internal">
        <lane id=":c70_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="101.18,78.50 101.75,82.50"/>
    </edge>
    <edge id=":c70_c0" function="crossing" crossingEdges="c70_c130 c130_c70">
        <lane id=":c70_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,80.50 96.50,80.50" outlineShape="103.60,82.50 96.40,82.50 96.25,79.75 95.83,78.50 103.50,78.50"/>
    </edge>
    <edge id=":c70_c1" function="crossing" crossingEdges="c70_b100 b100_c70">
        <lane id=":c70_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,59.50 103.50,59.50" outlineShape="96.40,57.50 103.60,57.50 103.50,61.50 95.83,61.50 96.25,60.25"/>
    </edge>
    <edge id=":c70_c2" function="crossing" crossingEdges="c70_m50 m50_c70">
        <lane id=":c70_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="89.50,73.50 89.50,66.50" outlineShape="87.50,73.60 87.50,66.40 90.25,66.25 91.50,65.83 91.50,74.17 90.25,73.75"/>
    </edge>
    <edge id=":c70_w0" function="walkingarea">
        <lane id=":c70_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="87.50,73.50 87.50,75.50 94.50,82.50 96.50,82.50 96.25,79.75 95.50,77.50 94.25,75.75 92.50,74.50 90.25,73.75"/>
    </edge>
    <edge id=":c70_w1" function="walkingarea">
        <lane id=":c70_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="103.50,78.50 103.50,82.50 105.50,82.50 105.50,57.50 103.50,57.50 103.50,61.50"/>
    </edge>
    <edge id=":c70_w2" function="walkingarea">
        <lane id=":c70_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="96.50,57.50 94.50,57.50 87.50,64.50 87.50,66.50 90.25,66.25 92.50,65.50 94.25,64.25 95.50,62.50 96.25,60.25"/>
    </edge>
    <edge id=":l70_0" function="internal">
        <lane id=":l70_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="-1.75,82.50 -1.75,57.50"/>
    </edge>
    <edge id=":l70_1" function="internal">
        <lane id=":l70_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="-1.75,82.50 -0.89,76.49"/>
    </edge>
    <edge id=":l70_6" function="internal">
        <lane id=":l70_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="-0.89,76.49 -0.86,76.27 1.81,71.81 6.27,69.14 12.50,68.25"/>
    </edge>
    <edge id=":l70_2" function="internal">
        <lane id=":l70_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="12.50,71.75 7.80,72.42 4.44,74.44 2.42,77.80 1.75,82.50"/>
    </edge>
    <edge id=":l70_3" function="internal">
        <lane id=":l70_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="12.50,71.75 6.27,70.86 1.81,68.19 -0.86,63.73 -1.75,57.50"/>
    </edge>
    <edge id=":l70_4" function="internal">
        <lane id=":l70_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="1.75,57.50 2.42,62.20 4.44,65.56 7.80,67.58 8.50,67.68"/>
    </edge>
    <edge id=":l70_5" function="internal">
        <lane id=":l70_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="1.75,57.50 1.75,82.50"/>
    </edge>
    <edge id=":l70_7" function="internal">
        <lane id=":l70_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="8.50,67.68 12.50,68.25"/>
    </edge>
    <edge id=":l70_c0" function="crossing" crossingEdges="l70_nw nw_l70">
        <lane id=":l70_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,80.50 -3.50,80.50" outlineShape="3.50,82.50 -3.50,82.50 -3.50,78.50 4.17,78.50 3.75,79.75"/>
    </edge>
    <edge id=":l70_c1" function="crossing" crossingEdges="l70_m50 m50_l70">
        <lane id=":l70_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="10.50,66.50 10.50,73.50" outlineShape="12.50,66.40 12.50,73.60 9.75,73.75 8.50,74.17 8.50,65.83 9.75,66.25"/>
    </edge>
    <edge id=":l70_c2" function="crossing" crossingEdges="l70_sw sw_l70">
        <lane id=":l70_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,59.50 3.50,59.50" outlineShape="-3.50,57.50 3.50,57.50 3.75,60.25 4.17,61.50 -3.50,61.50"/>
    </edge>
    <edge id=":l70_w0" function="walkingarea">
        <lane id=":l70_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="-3.50,61.50 -3.50,57.50 -5.50,57.50 -5.50,82.50 -3.50,82.50 -3.50,78.50"/>
    </edge>
    <edge id=":l70_w1" function="walkingarea">
        <lane id=":l70_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.50,82.50 5.50,82.50 12.50,75.50 12.50,73.50 9.75,73.75 7.50,74.50 5.75,75.75 4.50,77.50 3.75,79.75"/>
    </edge>
    <edge id=":l70_w2" function="walkingarea">
        <lane id=":l70_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.50,66.50 12.50,64.50 5.50,57.50 3.50,57.50 3.75,60.25 4.50,62.50 5.75,64.25 7.50,65.50 9.75,66.25"/>
    </edge>
    <edge id=":m150_0" function="internal">
        <lane id=":m150_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="162.50,131.75 137.50,131.75"/>
    </edge>
    <edge id=":m150_1" function="internal">
        <lane id=":m150_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="162.50,131.75 156.49,130.89"/>
    </edge>
    <edge id=":m150_6" function="internal">
        <lane id=":m150_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="156.49,130.89 156.27,130.86 151.81,128.19 149.14,123.73 148.25,117.50"/>
    </edge>
    <edge id=":m150_2" function="internal">
        <lane id=":m150_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="151.75,117.50 152.42,122.20 154.44,125.56 157.80,127.58 162.50,128.25"/>
    </edge>
    <edge id=":m150_3" function="internal">
        <lane id=":m150_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="151.75,117.50 150.86,123.73 148.19,128.19 143.73,130.86 137.50,131.75"/>
    </edge>
    <edge id=":m150_4" function="internal">
        <lane id=":m150_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="137.50,128.25 142.20,127.58 145.56,125.56 147.58,122.20 147.68,121.50"/>
    </edge>
    <edge id=":m150_5" function="internal">
        <lane id=":m150_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="137.50,128.25 162.50,128.25"/>
    </edge>
    <edge id=":m150_7" function="internal">
        <lane id=":m150_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="147.68,121.50 148.25,117.50"/>
    </edge>
    <edge id=":m150_c0" function="crossing" crossingEdges="m150_r130 r130_m150">
        <lane id=":m150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="160.50,126.50 160.50,133.50" outlineShape="162.50,126.40 162.50,133.60 158.50,133.50 158.50,125.83 159.75,126.25"/>
    </edge>
    <edge id=":m150_c1" function="crossing" crossingEdges="m150_b150 b150_m150">
        <lane id=":m150_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="146.50,119.50 153.50,119.50" outlineShape="146.40,117.50 153.60,117.50 153.75,120.25 154.17,121.50 145.83,121.50 146.25,120.25"/>
    </edge>
    <edge id=":m150_c2" function="crossing" crossingEdges="m150_c130 c130_m150">
        <lane id=":m150_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="139.50,133.50 139.50,126.50" outlineShape="137.50,133.60 137.50,126.40 140.25,126.25 141.50,125.83 141.50,133.50"/>
    </edge>
    <edge id=":m150_w0" function="walkingarea">
        <lane id=":m150_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="141.50,133.50 137.50,133.50 137.50,135.50 162.50,135.50 162.50,133.50 158.50,133.50"/>
    </edge>
    <edge id=":m150_w1" function="walkingarea">
        <lane id=":m150_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="162.50,126.50 162.50,124.50 155.50,117.50 153.50,117.50 153.75,120.25 154.50,122.50 155.75,124.25 157.50,125.50 159.75,126.25"/>
    </edge>
    <edge id=":m150_w2" function="walkingarea">
        <lane id=":m150_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="146.50,117.50 144.50,117.50 137.50,124.50 137.50,126.50 140.25,126.25 142.50,125.50 144.25,124.25 145.50,122.50 146.25,120.25"/>
    </edge>
    <edge id=":m50_0" function="internal">
        <lane id=":m50_0_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="48.25,82.50 47.58,77.80 45.56,74.44 42.20,72.42 37.50,71.75"/>
    </edge>
    <edge id=":m50_1" function="internal">
        <lane id=":m50_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="48.25,82.50 49.14,76.27 51.81,71.81 56.27,69.14 62.50,68.25"/>
    </edge>
    <edge id=":m50_2" function="internal">
        <lane id=":m50_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="62.50,71.75 57.80,72.42 54.44,74.44 52.42,77.80 52.32,78.50"/>
    </edge>
    <edge id=":m50_3" function="internal">
        <lane id=":m50_3_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="62.50,71.75 37.50,71.75"/>
    </edge>
    <edge id=":m50_6" function="internal">
        <lane id=":m50_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="52.32,78.50 51.75,82.50"/>
    </edge>
    <edge id=":m50_4" function="internal">
        <lane id=":m50_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="37.50,68.25 62.50,68.25"/>
    </edge>
    <edge id=":m50_5" function="internal">
        <lane id=":m50_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="37.50,68.25 43.51,69.11"/>
    </edge>
    <edge id=":m50_7" function="internal">
        <lane id=":m50_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="43.51,69.11 43.73,69.14 48.19,71.81 50.86,76.27 51.75,82.50"/>
    </edge>
    <edge id=":m50_c0" function="crossing" crossingEdges="m50_t50 t50_m50">
        <lane id=":m50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="53.50,80.50 46.50,80.50" outlineShape="53.50,82.50 46.50,82.50 46.25,79.75 45.83,78.50 54.17,78.50 53.75,79.75"/>
    </edge>
    <edge id=":m50_c1" function="crossing" crossingEdges="m50_c70 c70_m50">
        <lane id=":m50_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="60.50,66.50 60.50,73.50" outlineShape="62.50,66.40 62.50,73.60 59.75,73.75 58.50,74.17 58.50,66.50"/>
    </edge>
    <edge id=":m50_c2" function="crossing" crossingEdges="m50_l70 l70_m50">
        <lane id=":m50_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="39.50,73.50 39.50,66.50" outlineShape="37.50,73.60 37.50,66.40 41.50,66.50 41.50,74.17 40.25,73.75"/>
    </edge>
    <edge id=":m50_w0" function="walkingarea">
        <lane id=":m50_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="37.50,73.50 37.50,75.50 44.50,82.50 46.50,82.50 46.25,79.75 45.50,77.50 44.25,75.75 42.50,74.50 40.25,73.75"/>
    </edge>
    <edge id=":m50_w1" function="walkingarea">
        <lane id=":m50_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="53.50,82.50 55.50,82.50 62.50,75.50 62.50,73.50 59.75,73.75 57.50,74.50 55.75,75.75 54.50,77.50 53.75,79.75"/>
    </edge>
    <edge id=":m50_w2" function="walkingarea">
        <lane id=":m50_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="58.50,66.50 62.50,66.50 62.50,64.50 37.50,64.50 37.50,66.50 41.50,66.50"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="201.75,194.50 201.30,197.67 199.94,199.94 197.67,201.30 194.50,201.75"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="194.50,198.25 196.14,198.02 197.31,197.31 198.02,196.14 198.25,194.50"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_r130 r130_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,196.50 203.50,196.50" outlineShape="196.40,194.50 203.60,194.50 204.98,198.50 205.19,197.86 205.50,194.50 203.50,194.50 203.50,198.50 196.50,198.50 194.50,196.50 195.11,196.44 195.61,196.28 196.00,196.00 196.28,195.61 196.44,195.11"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="194.50,203.50 194.50,205.50 197.86,205.19 200.61,204.28 202.75,202.75 204.28,200.61 205.19,197.86 205.50,194.50 203.50,194.50 203.25,197.25 202.50,199.50 201.25,201.25 199.50,202.50 197.25,203.25"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="196.50,194.50 194.50,194.50 194.50,196.50 195.11,196.44 195.61,196.28 196.00,196.00 196.28,195.61 196.44,195.11"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="5.50,201.75 2.33,201.30 0.06,199.94 -1.30,197.67 -1.75,194.50"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="1.75,194.50 1.98,196.14 2.69,197.31 3.86,198.02 5.50,198.25"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_t50 t50_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,196.50 3.50,203.50" outlineShape="5.50,196.40 5.50,203.60 1.50,204.98 2.14,205.19 5.50,205.50 5.50,203.50 1.50,203.50 1.50,196.50 3.50,194.50 3.56,195.11 3.72,195.61 4.00,196.00 4.39,196.28 4.89,196.44"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="-3.50,194.50 -5.50,194.50 -5.19,197.86 -4.28,200.61 -2.75,202.75 -0.61,204.28 2.14,205.19 5.50,205.50 5.50,203.50 2.75,203.25 0.50,202.50 -1.25,201.25 -2.50,199.50 -3.25,197.25"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.50,196.50 5.50,194.50 3.50,194.50 3.56,195.11 3.72,195.61 4.00,196.00 4.39,196.28 4.89,196.44"/>
    </edge>
    <edge id=":r130_0" function="internal">
        <lane id=":r130_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="198.25,142.50 197.58,137.80 195.56,134.44 192.20,132.42 191.50,132.32"/>
    </edge>
    <edge id=":r130_1" function="internal">
        <lane id=":r130_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="198.25,142.50 198.25,117.50"/>
    </edge>
    <edge id=":r130_6" function="internal">
        <lane id=":r130_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="191.50,132.32 187.50,131.75"/>
    </edge>
    <edge id=":r130_2" function="internal">
        <lane id=":r130_2_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="201.75,117.50 201.75,142.50"/>
    </edge>
    <edge id=":r130_3" function="internal">
        <lane id=":r130_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="201.75,117.50 200.89,123.51"/>
    </edge>
    <edge id=":r130_7" function="internal">
        <lane id=":r130_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="200.89,123.51 200.86,123.73 198.19,128.19 193.73,130.86 187.50,131.75"/>
    </edge>
    <edge id=":r130_4" function="internal">
        <lane id=":r130_4_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="187.50,128.25 192.20,127.58 195.56,125.56 197.58,122.20 198.25,117.50"/>
    </edge>
    <edge id=":r130_5" function="internal">
        <lane id=":r130_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="187.50,128.25 193.73,129.14 198.19,131.81 200.86,136.27 201.75,142.50"/>
    </edge>
    <edge id=":r130_c0" function="crossing" crossingEdges="r130_ne ne_r130">
        <lane id=":r130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,140.50 196.50,140.50" outlineShape="203.60,142.50 196.40,142.50 196.25,139.75 195.83,138.50 203.50,138.50"/>
    </edge>
    <edge id=":r130_c1" function="crossing" crossingEdges="r130_se se_r130">
        <lane id=":r130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,119.50 203.50,119.50" outlineShape="196.40,117.50 203.60,117.50 203.50,121.50 195.83,121.50 196.25,120.25"/>
    </edge>
    <edge id=":r130_c2" function="crossing" crossingEdges="r130_m150 m150_r130">
        <lane id=":r130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,133.50 189.50,126.50" outlineShape="187.50,133.60 187.50,126.40 190.25,126.25 191.50,125.83 191.50,134.17 190.25,133.75"/>
    </edge>
    <edge id=":r130_w0" function="walkingarea">
        <lane id=":r130_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="187.50,133.50 187.50,135.50 194.50,142.50 196.50,142.50 196.25,139.75 195.50,137.50 194.25,135.75 192.50,134.50 190.25,133.75"/>
    </edge>
    <edge id=":r130_w1" function="walkingarea">
        <lane id=":r130_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="203.50,138.50 203.50,142.50 205.50,142.50 205.50,117.50 203.50,117.50 203.50,121.50"/>
    </edge>
    <edge id=":r130_w2" function="walkingarea">
        <lane id=":r130_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="196.50,117.50 194.50,117.50 187.50,124.50 187.50,126.50 190.25,126.25 192.50,125.50 194.25,124.25 195.50,122.50 196.25,120.25"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="198.25,5.50 198.02,3.86 197.31,2.69 196.14,1.98 194.50,1.75"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="194.50,-1.75 197.67,-1.30 199.94,0.06 201.30,2.33 201.75,5.50"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_r130 r130_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,3.50 196.50,3.50" outlineShape="203.60,5.50 196.40,5.50 194.50,3.50 194.50,5.50 196.40,5.50 196.50,1.50 203.50,1.50 204.98,1.50 204.28,-0.61 202.75,-2.75 200.61,-4.28 197.86,-5.19 194.50,-5.50 194.50,-3.50 197.25,-3.25 199.50,-2.50 201.25,-1.25 202.50,0.50 203.25,2.75"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="194.50,3.50 194.50,5.50 196.50,5.50 196.44,4.89 196.28,4.39 196.00,4.00 195.61,3.72 195.11,3.56"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="203.50,5.50 205.50,5.50 205.19,2.14 204.28,-0.61 202.75,-2.75 200.61,-4.28 197.86,-5.19 194.50,-5.50 194.50,-3.50 197.25,-3.25 199.50,-2.50 201.25,-1.25 202.50,0.50 203.25,2.75"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="-1.75,5.50 -1.30,2.33 0.06,0.06 2.33,-1.30 5.50,-1.75"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="5.50,1.75 3.86,1.98 2.69,2.69 1.98,3.86 1.75,5.50"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_l70 l70_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,3.50 -3.50,3.50" outlineShape="3.50,5.50 -3.50,5.50 -4.98,1.50 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.50,1.50 3.50,1.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="5.50,-3.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.25,2.75 -2.50,0.50 -1.25,-1.25 0.50,-2.50 2.75,-3.25"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.50,5.50 5.50,5.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":t100_0" function="internal">
        <lane id=":t100_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="112.50,201.75 87.50,201.75"/>
    </edge>
    <edge id=":t100_1" function="internal">
        <lane id=":t100_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="112.50,201.75 106.49,200.89"/>
    </edge>
    <edge id=":t100_6" function="internal">
        <lane id=":t100_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="106.49,200.89 106.27,200.86 101.81,198.19 99.14,193.73 98.25,187.50"/>
    </edge>
    <edge id=":t100_2" function="internal">
        <lane id=":t100_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="101.75,187.50 102.42,192.20 104.44,195.56 107.80,197.58 112.50,198.25"/>
    </edge>
    <edge id=":t100_3" function="internal">
        <lane id=":t100_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="101.75,187.50 100.86,193.73 98.19,198.19 93.73,200.86 87.50,201.75"/>
    </edge>
    <edge id=":t100_4" function="internal">
        <lane id=":t100_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="87.50,198.25 92.20,197.58 95.56,195.56 97.58,192.20 97.68,191.50"/>
    </edge>
    <edge id=":t100_5" function="internal">
        <lane id=":t100_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="87.50,198.25 112.50,198.25"/>
    </edge>
    <edge id=":t100_7" function="internal">
        <lane id=":t100_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="97.68,191.50 98.25,187.50"/>
    </edge>
    <edge id=":t100_c0" function="crossing" crossingEdges="t100_t150 t150_t100">
        <lane id=":t100_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="110.50,196.50 110.50,203.50" outlineShape="112.50,196.40 112.50,203.60 108.50,203.50 108.50,195.83 109.75,196.25"/>
    </edge>
    <edge id=":t100_c1" function="crossing" crossingEdges="t100_c130 c130_t100">
        <lane id=":t100_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,189.50 103.50,189.50" outlineShape="96.40,187.50 103.60,187.50 103.75,190.25 104.17,191.50 95.83,191.50 96.25,190.25"/>
    </edge>
    <edge id=":t100_c2" function="crossing" crossingEdges="t100_t50 t50_t100">
        <lane id=":t100_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="89.50,203.50 89.50,196.50" outlineShape="87.50,203.60 87.50,196.40 90.25,196.25 91.50,195.83 91.50,203.50"/>
    </edge>
    <edge id=":t100_w0" function="walkingarea">
        <lane id=":t100_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="91.50,203.50 87.50,203.50 87.50,205.50 112.50,205.50 112.50,203.50 108.50,203.50"/>
    </edge>
    <edge id=":t100_w1" function="walkingarea">
        <lane id=":t100_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="112.50,196.50 112.50,194.50 105.50,187.50 103.50,187.50 103.75,190.25 104.50,192.50 105.75,194.25 107.50,195.50 109.75,196.25"/>
    </edge>
    <edge id=":t100_w2" function="walkingarea">
        <lane id=":t100_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="96.50,187.50 94.50,187.50 87.50,194.50 87.50,196.50 90.25,196.25 92.50,195.50 94.25,194.25 95.50,192.50 96.25,190.25"/>
    </edge>
    <edge id=":t150_0" function="internal">
        <lane id=":t150_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.50" shape="152.00,201.75 148.00,201.75"/>
    </edge>
    <edge id=":t150_1" function="internal">
        <lane id=":t150_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.50" shape="148.00,198.25 152.00,198.25"/>
    </edge>
    <edge id=":t150_c0" function="crossing" crossingEdges="t150_ne ne_t150">
        <lane id=":t150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="150.00,196.50 150.00,203.50" outlineShape="152.00,196.40 152.00,203.60 148.00,204.50 148.00,205.50 152.00,205.50 152.00,203.50 148.00,203.50 148.00,196.50"/>
    </edge>
    <edge id=":t150_w0" function="walkingarea">
        <lane id=":t150_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="148.00,203.50 148.00,205.50 152.00,205.50 152.00,203.50 148.00,203.50"/>
    </edge>
    <edge id=":t150_w1" function="walkingarea">
        <lane id=":t150_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="148.00,196.50 152.00,196.50 152.00,194.50 148.00,194.50 148.00,196.50"/>
    </edge>
    <edge id=":t50_0" function="internal">
        <lane id=":t50_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="62.50,201.75 37.50,201.75"/>
    </edge>
    <edge id=":t50_1" function="internal">
        <lane id=":t50_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="62.50,201.75 56.49,200.89"/>
    </edge>
    <edge id=":t50_6" function="internal">
        <lane id=":t50_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="56.49,200.89 56.27,200.86 51.81,198.19 49.14,193.73 48.25,187.50"/>
    </edge>
    <edge id=":t50_2" function="internal">
        <lane id=":t50_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="51.75,187.50 52.42,192.20 54.44,195.56 57.80,197.58 62.50,198.25"/>
    </edge>
    <edge id=":t50_3" function="internal">
        <lane id=":t50_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="51.75,187.50 50.86,193.73 48.19,198.19 43.73,200.86 37.50,201.75"/>
    </edge>
    <edge id=":t50_4" function="internal">
        <lane id=":t50_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="37.50,198.25 42.20,197.58 45.56,195.56 47.58,192.20 47.68,191.50"/>
    </edge>
    <edge id=":t50_5" function="internal">
        <lane id=":t50_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="37.50,198.25 62.50,198.25"/>
    </edge>
    <edge id=":t50_7" function="internal">
        <lane id=":t50_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="47.68,191.50 48.25,187.50"/>
    </edge>
    <edge id=":t50_c0" function="crossing" crossingEdges="t50_t100 t100_t50">
        <lane id=":t50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="60.50,196.50 60.50,203.50" outlineShape="62.50,196.40 62.50,203.60 58.50,203.50 58.50,195.83 59.75,196.25"/>
    </edge>
    <edge id=":t50_c1" function="crossing" crossingEdges="t50_m50 m50_t50">
        <lane id=":t50_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="46.50,189.50 53.50,189.50" outlineShape="46.50,187.50 53.50,187.50 53.75,190.25 54.17,191.50 45.83,191.50 46.25,190.25"/>
    </edge>
    <edge id=":t50_c2" function="crossing" crossingEdges="t50_nw nw_t50">
        <lane id=":t50_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="39.50,203.50 39.50,196.50" outlineShape="37.50,203.60 37.50,196.40 40.25,196.25 41.50,195.83 41.50,203.50"/>
    </edge>
    <edge id=":t50_w0" function="walkingarea">
        <lane id=":t50_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="41.50,203.50 37.50,203.50 37.50,205.50 62.50,205.50 62.50,203.50 58.50,203.50"/>
    </edge>
    <edge id=":t50_w1" function="walkingarea">
        <lane id=":t50_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="62.50,196.50 62.50,194.50 55.50,187.50 53.50,187.50 53.75,190.25 54.50,192.50 55.75,194.25 57.50,195.50 59.75,196.25"/>
    </edge>
    <edge id=":t50_w2" function="walkingarea">
        <lane id=":t50_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="46.50,187.50 44.50,187.50 37.50,194.50 37.50,196.50 40.25,196.25 42.50,195.50 44.25,194.25 45.50,192.50 46.25,190.25"/>
    </edge>

    <edge id="b100_b150" from="b100" to="b150" priority="2">
        <lane id="b100_b150_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="112.50,-4.50 137.50,-4.50"/>
        <lane id="b100_b150_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="112.50,-1.75 137.50,-1.75"/>
    </edge>
    <edge id="b100_b50" from="b100" to="b50" priority="2">
        <lane id="b100_b50_0" index="0" allow="pedestrian" speed="8.33" length="35.50" width="2.00" shape="87.50,4.50 52.00,4.50"/>
        <lane id="b100_b50_1" index="1" disallow="pedestrian" speed="8.33" length="35.50" width="3.50" shape="87.50,1.75 52.00,1.75"/>
    </edge>
    <edge id="b100_c70" from="b100" to="c70" priority="2">
        <lane id="b100_c70_0" index="0" allow="pedestrian" speed="8.33" length="45.00" width="2.00" shape="104.50,12.50 104.50,57.50"/>
        <lane id="b100_c70_1" index="1" disallow="pedestrian" speed="8.33" length="45.00" width="3.50" shape="101.75,12.50 101.75,57.50"/>
    </edge>
    <edge id="b150_b100" from="b150" to="b100" priority="2">
        <lane id="b150_b100_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="137.50,4.50 112.50,4.50"/>
        <lane id="b150_b100_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="137.50,1.75 112.50,1.75"/>
    </edge>
    <edge id="b150_m150" from="b150" to="m150" priority="1">
        <lane id="b150_m150_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="154.50,12.50 154.50,117.50"/>
        <lane id="b150_m150_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="151.75,12.50 151.75,117.50"/>
    </edge>
    <edge id="b150_se" from="b150" to="se" priority="2">
        <lane id="b150_se_0" index="0" allow="pedestrian" speed="8.33" length="32.00" width="2.00" shape="162.50,-4.50 194.50,-4.50"/>
        <lane id="b150_se_1" index="1" disallow="pedestrian" speed="8.33" length="32.00" width="3.50" shape="162.50,-1.75 194.50,-1.75"/>
    </edge>
    <edge id="b50_b100" from="b50" to="b100" priority="2">
        <lane id="b50_b100_0" index="0" allow="pedestrian" speed="8.33" length="35.50" width="2.00" shape="52.00,-4.50 87.50,-4.50"/>
        <lane id="b50_b100_1" index="1" disallow="pedestrian" speed="8.33" length="35.50" width="3.50" shape="52.00,-1.75 87.50,-1.75"/>
    </edge>
    <edge id="b50_sw" from="b50" to="sw" priority="2">
        <lane id="b50_sw_0" index="0" allow="pedestrian" speed="8.33" length="42.50" width="2.00" shape="48.00,4.50 5.50,4.50"/>
        <lane id="b50_sw_1" index="1" disallow="pedestrian" speed="8.33" length="42.50" width="3.50" shape="48.00,1.75 5.50,1.75"/>
    </edge>
    <edge id="c130_c70" from="c130" to="c70" priority="2">
        <lane id="c130_c70_0" index="0" allow="pedestrian" speed="8.33" length="35.00" width="2.00" shape="95.50,117.50 95.50,82.50"/>
        <lane id="c130_c70_1" index="1" disallow="pedestrian" speed="8.33" length="35.00" width="3.50" shape="98.25,117.50 98.25,82.50"/>
    </edge>
    <edge id="c130_m150" from="c130" to="m150" priority="1">
        <lane id="c130_m150_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="112.50,125.50 137.50,125.50"/>
        <lane id="c130_m150_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="112.50,128.25 137.50,128.25"/>
    </edge>
    <edge id="c130_t100" from="c130" to="t100" priority="2">
        <lane id="c130_t100_0" index="0" allow="pedestrian" speed="8.33" length="45.00" width="2.00" shape="104.50,142.50 104.50,187.50"/>
        <lane id="c130_t100_1" index="1" disallow="pedestrian" speed="8.33" length="45.00" width="3.50" shape="101.75,142.50 101.75,187.50"/>
    </edge>
    <edge id="c70_b100" from="c70" to="b100" priority="2">
        <lane id="c70_b100_0" index="0" allow="pedestrian" speed="8.33" length="45.00" width="2.00" shape="95.50,57.50 95.50,12.50"/>
        <lane id="c70_b100_1" index="1" disallow="pedestrian" speed="8.33" length="45.00" width="3.50" shape="98.25,57.50 98.25,12.50"/>
    </edge>
    <edge id="c70_c130" from="c70" to="c130" priority="2">
        <lane id="c70_c130_0" index="0" allow="pedestrian" speed="8.33" length="35.00" width="2.00" shape="104.50,82.50 104.50,117.50"/>
        <lane id="c70_c130_1" index="1" disallow="pedestrian" speed="8.33" length="35.00" width="3.50" shape="101.75,82.50 101.75,117.50"/>
    </edge>
    <edge id="c70_m50" from="c70" to="m50" priority="1">
        <lane id="c70_m50_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="87.50,74.50 62.50,74.50"/>
        <lane id="c70_m50_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="87.50,71.75 62.50,71.75"/>
    </edge>
    <edge id="l70_m50" from="l70" to="m50" priority="1">
        <lane id="l70_m50_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="12.50,65.50 37.50,65.50"/>
        <lane id="l70_m50_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="12.50,68.25 37.50,68.25"/>
    </edge>
    <edge id="l70_nw" from="l70" to="nw" priority="2">
        <lane id="l70_nw_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="4.50,82.50 4.50,194.50"/>
        <lane id="l70_nw_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="1.75,82.50 1.75,194.50"/>
    </edge>
    <edge id="l70_sw" from="l70" to="sw" priority="2">
        <lane id="l70_sw_0" index="0" allow="pedestrian" speed="8.33" length="52.00" width="2.00" shape="-4.50,57.50 -4.50,5.50"/>
        <lane id="l70_sw_1" index="1" disallow="pedestrian" speed="8.33" length="52.00" width="3.50" shape="-1.75,57.50 -1.75,5.50"/>
    </edge>
    <edge id="m150_b150" from="m150" to="b150" priority="1">
        <lane id="m150_b150_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="145.50,117.50 145.50,12.50"/>
        <lane id="m150_b150_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="148.25,117.50 148.25,12.50"/>
    </edge>
    <edge id="m150_c130" from="m150" to="c130" priority="1">
        <lane id="m150_c130_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="137.50,134.50 112.50,134.50"/>
        <lane id="m150_c130_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="137.50,131.75 112.50,131.75"/>
    </edge>
    <edge id="m150_r130" from="m150" to="r130" priority="1">
        <lane id="m150_r130_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="162.50,125.50 187.50,125.50"/>
        <lane id="m150_r130_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="162.50,128.25 187.50,128.25"/>
    </edge>
    <edge id="m50_c70" from="m50" to="c70" priority="1">
        <lane id="m50_c70_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="62.50,65.50 87.50,65.50"/>
        <lane id="m50_c70_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="62.50,68.25 87.50,68.25"/>
    </edge>
    <edge id="m50_l70" from="m50" to="l70" priority="1">
        <lane id="m50_l70_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="37.50,74.50 12.50,74.50"/>
        <lane id="m50_l70_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="37.50,71.75 12.50,71.75"/>
    </edge>
    <edge id="m50_t50" from="m50" to="t50" priority="1">
        <lane id="m50_t50_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="54.50,82.50 54.50,187.50"/>
        <lane id="m50_t50_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="51.75,82.50 51.75,187.50"/>
    </edge>
    <edge id="ne_r130" from="ne" to="r130" priority="2">
        <lane id="ne_r130_0" index="0" allow="pedestrian" speed="8.33" length="52.00" width="2.00" shape="195.50,194.50 195.50,142.50"/>
        <lane id="ne_r130_1" index="1" disallow="pedestrian" speed="8.33" length="52.00" width="3.50" shape="198.25,194.50 198.25,142.50"/>
    </edge>
    <edge id="ne_t150" from="ne" to="t150" priority="2">
        <lane id="ne_t150_0" index="0" allow="pedestrian" speed="8.33" length="42.50" width="2.00" shape="194.50,204.50 152.00,204.50"/>
        <lane id="ne_t150_1" index="1" disallow="pedestrian" speed="8.33" length="42.50" width="3.50" shape="194.50,201.75 152.00,201.75"/>
    </edge>
    <edge id="nw_l70" from="nw" to="l70" priority="2">
        <lane id="nw_l70_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="-4.50,194.50 -4.50,82.50"/>
        <lane id="nw_l70_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="-1.75,194.50 -1.75,82.50"/>
    </edge>
    <edge id="nw_t50" from="nw" to="t50" priority="2">
        <lane id="nw_t50_0" index="0" allow="pedestrian" speed="8.33" length="32.00" width="2.00" shape="5.50,195.50 37.50,195.50"/>
        <lane id="nw_t50_1" index="1" disallow="pedestrian" speed="8.33" length="32.00" width="3.50" shape="5.50,198.25 37.50,198.25"/>
    </edge>
    <edge id="r130_m150" from="r130" to="m150" priority="1">
        <lane id="r130_m150_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="187.50,134.50 162.50,134.50"/>
        <lane id="r130_m150_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="187.50,131.75 162.50,131.75"/>
    </edge>
    <edge id="r130_ne" from="r130" to="ne" priority="2">
        <lane id="r130_ne_0" index="0" allow="pedestrian" speed="8.33" length="52.00" width="2.00" shape="204.50,142.50 204.50,194.50"/>
        <lane id="r130_ne_1" index="1" disallow="pedestrian" speed="8.33" length="52.00" width="3.50" shape="201.75,142.50 201.75,194.50"/>
    </edge>
    <edge id="r130_se" from="r130" to="se" priority="2">
        <lane id="r130_se_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="195.50,117.50 195.50,5.50"/>
        <lane id="r130_se_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="198.25,117.50 198.25,5.50"/>
    </edge>
    <edge id="se_b150" from="se" to="b150" priority="2">
        <lane id="se_b150_0" index="0" allow="pedestrian" speed="8.33" length="32.00" width="2.00" shape="194.50,4.50 162.50,4.50"/>
        <lane id="se_b150_1" index="1" disallow="pedestrian" speed="8.33" length="32.00" width="3.50" shape="194.50,1.75 162.50,1.75"/>
    </edge>
    <edge id="se_r130" from="se" to="r130" priority="2">
        <lane id="se_r130_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="204.50,5.50 204.50,117.50"/>
        <lane id="se_r130_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="201.75,5.50 201.75,117.50"/>
    </edge>
    <edge id="sw_b50" from="sw" to="b50" priority="2">
        <lane id="sw_b50_0" index="0" allow="pedestrian" speed="8.33" length="42.50" width="2.00" shape="5.50,-4.50 48.00,-4.50"/>
        <lane id="sw_b50_1" index="1" disallow="pedestrian" speed="8.33" length="42.50" width="3.50" shape="5.50,-1.75 48.00,-1.75"/>
    </edge>
    <edge id="sw_l70" from="sw" to="l70" priority="2">
        <lane id="sw_l70_0" index="0" allow="pedestrian" speed="8.33" length="52.00" width="2.00" shape="4.50,5.50 4.50,57.50"/>
        <lane id="sw_l70_1" index="1" disallow="pedestrian" speed="8.33" length="52.00" width="3.50" shape="1.75,5.50 1.75,57.50"/>
    </edge>
    <edge id="t100_c130" from="t100" to="c130" priority="2">
        <lane id="t100_c130_0" index="0" allow="pedestrian" speed="8.33" length="45.00" width="2.00" shape="95.50,187.50 95.50,142.50"/>
        <lane id="t100_c130_1" index="1" disallow="pedestrian" speed="8.33" length="45.00" width="3.50" shape="98.25,187.50 98.25,142.50"/>
    </edge>
    <edge id="t100_t150" from="t100" to="t150" priority="2">
        <lane id="t100_t150_0" index="0" allow="pedestrian" speed="8.33" length="35.50" width="2.00" shape="112.50,195.50 148.00,195.50"/>
        <lane id="t100_t150_1" index="1" disallow="pedestrian" speed="8.33" length="35.50" width="3.50" shape="112.50,198.25 148.00,198.25"/>
    </edge>
    <edge id="t100_t50" from="t100" to="t50" priority="2">
        <lane id="t100_t50_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="87.50,204.50 62.50,204.50"/>
        <lane id="t100_t50_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="87.50,201.75 62.50,201.75"/>
    </edge>
    <edge id="t150_ne" from="t150" to="ne" priority="2">
        <lane id="t150_ne_0" index="0" allow="pedestrian" speed="8.33" length="42.50" width="2.00" shape="152.00,195.50 194.50,195.50"/>
        <lane id="t150_ne_1" index="1" disallow="pedestrian" speed="8.33" length="42.50" width="3.50" shape="152.00,198.25 194.50,198.25"/>
    </edge>
    <edge id="t150_t100" from="t150" to="t100" priority="2">
        <lane id="t150_t100_0" index="0" allow="pedestrian" speed="8.33" length="35.50" width="2.00" shape="148.00,204.50 112.50,204.50"/>
        <lane id="t150_t100_1" index="1" disallow="pedestrian" speed="8.33" length="35.50" width="3.50" shape="148.00,201.75 112.50,201.75"/>
    </edge>
    <edge id="t50_m50" from="t50" to="m50" priority="1">
        <lane id="t50_m50_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="45.50,187.50 45.50,82.50"/>
        <lane id="t50_m50_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="48.25,187.50 48.25,82.50"/>
    </edge>
    <edge id="t50_nw" from="t50" to="nw" priority="2">
        <lane id="t50_nw_0" index="0" allow="pedestrian" speed="8.33" length="32.00" width="2.00" shape="37.50,204.50 5.50,204.50"/>
        <lane id="t50_nw_1" index="1" disallow="pedestrian" speed="8.33" length="32.00" width="3.50" shape="37.50,201.75 5.50,201.75"/>
    </edge>
    <edge id="t50_t100" from="t50" to="t100" priority="2">
        <lane id="t50_t100_0" index="0" allow="pedestrian" speed="8.33" length="25.00" width="2.00" shape="62.50,195.50 87.50,195.50"/>
        <lane id="t50_t100_1" index="1" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="62.50,198.25 87.50,198.25"/>
    </edge>

    <tlLogic id="c130" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="c70" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="b100" type="priority" x="100.00" y="0.00" incLanes="c70_b100_0 c70_b100_1 b150_b100_0 b150_b100_1 b50_b100_0 b50_b100_1 :b100_w1_0 :b100_w2_0 :b100_w0_0" intLanes=":b100_0_0 :b100_1_0 :b100_6_0 :b100_3_0 :b100_4_0 :b100_7_0 :b100_c0_0 :b100_c1_0 :b100_c2_0" shape="94.50,12.50 105.50,12.50 105.69,10.36 106.28,8.61 107.25,7.25 108.61,6.28 110.36,5.69 112.50,5.50 112.50,-5.50 87.50,-5.50 87.50,5.50 89.64,5.69 91.39,6.28 92.75,7.25 93.72,8.61 94.31,10.36" radius="7.00">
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
    <junction id="b150" type="priority" x="150.00" y="0.00" incLanes="m150_b150_0 m150_b150_1 se_b150_0 se_b150_1 b100_b150_0 b100_b150_1 :b150_w1_0 :b150_w2_0 :b150_w0_0" intLanes=":b150_0_0 :b150_1_0 :b150_6_0 :b150_3_0 :b150_4_0 :b150_7_0 :b150_c0_0 :b150_c1_0 :b150_c2_0" shape="144.50,12.50 155.50,12.50 155.69,10.36 156.28,8.61 157.25,7.25 158.61,6.28 160.36,5.69 162.50,5.50 162.50,-5.50 137.50,-5.50 137.50,5.50 139.64,5.69 141.39,6.28 142.75,7.25 143.72,8.61 144.31,10.36" radius="7.00">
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
    <junction id="b50" type="priority" x="50.00" y="0.00" incLanes="b100_b50_0 b100_b50_1 sw_b50_0 sw_b50_1 :b50_w1_0" intLanes=":b50_0_0 :b50_1_0 :b50_c0_0" shape="52.00,5.50 52.00,-5.50 48.00,-5.50 48.00,5.50" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c130" type="traffic_light" x="100.00" y="130.00" incLanes="t100_c130_0 t100_c130_1 m150_c130_0 m150_c130_1 c70_c130_0 c70_c130_1 :c130_w1_0 :c130_w2_0 :c130_w0_0" intLanes=":c130_0_0 :c130_6_0 :c130_7_0 :c130_8_0 :c130_9_0 :c130_5_0 :c130_c0_0 :c130_c1_0 :c130_c2_0" shape="94.50,142.50 105.50,142.50 105.69,140.36 106.28,138.61 107.25,137.25 108.61,136.28 110.36,135.69 112.50,135.50 112.50,124.50 110.36,124.31 108.61,123.72 107.25,122.75 106.28,121.39 105.69,119.64 105.50,117.50 94.50,117.50" radius="7.00">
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
    <junction id="c70" type="traffic_light" x="100.00" y="70.00" incLanes="c130_c70_0 c130_c70_1 b100_c70_0 b100_c70_1 m50_c70_0 m50_c70_1 :c70_w1_0 :c70_w2_0 :c70_w0_0" intLanes=":c70_6_0 :c70_1_0 :c70_2_0 :c70_7_0 :c70_8_0 :c70_9_0 :c70_c0_0 :c70_c1_0 :c70_c2_0" shape="94.50,82.50 105.50,82.50 105.50,57.50 94.50,57.50 94.31,59.64 93.72,61.39 92.75,62.75 91.39,63.72 89.64,64.31 87.50,64.50 87.50,75.50 89.64,75.69 91.39,76.28 92.75,77.25 93.72,78.61 94.31,80.36" radius="7.00">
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
    <junction id="l70" type="priority" x="0.00" y="70.00" incLanes="nw_l70_0 nw_l70_1 m50_l70_0 m50_l70_1 sw_l70_0 sw_l70_1 :l70_w1_0 :l70_w2_0 :l70_w0_0" intLanes=":l70_0_0 :l70_6_0 :l70_2_0 :l70_3_0 :l70_7_0 :l70_5_0 :l70_c0_0 :l70_c1_0 :l70_c2_0" shape="-5.50,82.50 5.50,82.50 5.69,80.36 6.28,78.61 7.25,77.25 8.61,76.28 10.36,75.69 12.50,75.50 12.50,64.50 10.36,64.31 8.61,63.72 7.25,62.75 6.28,61.39 5.69,59.64 5.50,57.50 -5.50,57.50" radius="7.00">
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
    <junction id="m150" type="priority" x="150.00" y="130.00" incLanes="r130_m150_0 r130_m150_1 b150_m150_0 b150_m150_1 c130_m150_0 c130_m150_1 :m150_w1_0 :m150_w2_0 :m150_w0_0" intLanes=":m150_0_0 :m150_6_0 :m150_2_0 :m150_3_0 :m150_7_0 :m150_5_0 :m150_c0_0 :m150_c1_0 :m150_c2_0" shape="162.50,135.50 162.50,124.50 160.36,124.31 158.61,123.72 157.25,122.75 156.28,121.39 155.69,119.64 155.50,117.50 144.50,117.50 144.31,119.64 143.72,121.39 142.75,122.75 141.39,123.72 139.64,124.31 137.50,124.50 137.50,135.50" radius="7.00">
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
    <junction id="m50" type="priority" x="50.00" y="70.00" incLanes="t50_m50_0 t50_m50_1 c70_m50_0 c70_m50_1 l70_m50_0 l70_m50_1 :m50_w1_0 :m50_w2_0 :m50_w0_0" intLanes=":m50_0_0 :m50_1_0 :m50_6_0 :m50_3_0 :m50_4_0 :m50_7_0 :m50_c0_0 :m50_c1_0 :m50_c2_0" shape="44.50,82.50 55.50,82.50 55.69,80.36 56.28,78.61 57.25,77.25 58.61,76.28 60.36,75.69 62.50,75.50 62.50,64.50 37.50,64.50 37.50,75.50 39.64,75.69 41.39,76.28 42.75,77.25 43.72,78.61 44.31,80.36" radius="7.00">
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
    <junction id="ne" type="priority" x="200.00" y="200.00" incLanes="r130_ne_0 r130_ne_1 t150_ne_0 t150_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="205.50,194.50 194.50,194.50 194.50,205.50 197.86,205.19 200.61,204.28 202.75,202.75 204.28,200.61 205.19,197.86" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="0.00" y="200.00" incLanes="t50_nw_0 t50_nw_1 l70_nw_0 l70_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="5.50,205.50 5.50,194.50 -5.50,194.50 -5.19,197.86 -4.28,200.61 -2.75,202.75 -0.61,204.28 2.14,205.19" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="r130" type="priority" x="200.00" y="130.00" incLanes="ne_r130_0 ne_r130_1 se_r130_0 se_r130_1 m150_r130_0 m150_r130_1 :r130_w1_0 :r130_w2_0 :r130_w0_0" intLanes=":r130_6_0 :r130_1_0 :r130_2_0 :r130_7_0 :r130_4_0 :r130_5_0 :r130_c0_0 :r130_c1_0 :r130_c2_0" shape="194.50,142.50 205.50,142.50 205.50,117.50 194.50,117.50 194.31,119.64 193.72,121.39 192.75,122.75 191.39,123.72 189.64,124.31 187.50,124.50 187.50,135.50 189.64,135.69 191.39,136.28 192.75,137.25 193.72,138.61 194.31,140.36" radius="7.00">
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
    <junction id="se" type="priority" x="200.00" y="0.00" incLanes="r130_se_0 r130_se_1 b150_se_0 b150_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="194.50,5.50 205.50,5.50 205.19,2.14 204.28,-0.61 202.75,-2.75 200.61,-4.28 197.86,-5.19 194.50,-5.50" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="l70_sw_0 l70_sw_1 b50_sw_0 b50_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.50,5.50 5.50,5.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="t100" type="priority" x="100.00" y="200.00" incLanes="t150_t100_0 t150_t100_1 c130_t100_0 c130_t100_1 t50_t100_0 t50_t100_1 :t100_w1_0 :t100_w2_0 :t100_w0_0" intLanes=":t100_0_0 :t100_6_0 :t100_2_0 :t100_3_0 :t100_7_0 :t100_5_0 :t100_c0_0 :t100_c1_0 :t100_c2_0" shape="112.50,205.50 112.50,194.50 110.36,194.31 108.61,193.72 107.25,192.75 106.28,191.39 105.69,189.64 105.50,187.50 94.50,187.50 94.31,189.64 93.72,191.39 92.75,192.75 91.39,193.72 89.64,194.31 87.50,194.50 87.50,205.50" radius="7.00">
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
    <junction id="t150" type="priority" x="150.00" y="200.00" incLanes="ne_t150_0 ne_t150_1 t100_t150_0 t100_t150_1 :t150_w1_0" intLanes=":t150_0_0 :t150_1_0 :t150_c0_0" shape="152.00,205.50 152.00,194.50 148.00,194.50 148.00,205.50" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="t50" type="priority" x="50.00" y="200.00" incLanes="t100_t50_0 t100_t50_1 m50_t50_0 m50_t50_1 nw_t50_0 nw_t50_1 :t50_w1_0 :t50_w2_0 :t50_w0_0" intLanes=":t50_0_0 :t50_6_0 :t50_2_0 :t50_3_0 :t50_7_0 :t50_5_0 :t50_c0_0 :t50_c1_0 :t50_c2_0" shape="62.50,205.50 62.50,194.50 60.36,194.31 58.61,193.72 57.25,192.75 56.28,191.39 55.69,189.64 55.50,187.50 44.50,187.50 44.31,189.64 43.72,191.39 42.75,192.75 41.39,193.72 39.64,194.31 37.50,194.50 37.50,205.50" radius="7.00">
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

    <junction id=":b100_6_0" type="internal" x="102.32" y="8.50" incLanes=":b100_2_0" intLanes=":b100_5_0 :b100_c0_0 :b100_c1_0"/>
    <junction id=":b100_7_0" type="internal" x="93.51" y="-0.89" incLanes=":b100_5_0 b150_b100_1" intLanes=":b100_1_0 :b100_2_0 :b100_3_0 :b100_c0_0 :b100_c2_0"/>
    <junction id=":b150_6_0" type="internal" x="152.32" y="8.50" incLanes=":b150_2_0" intLanes=":b150_5_0 :b150_c0_0 :b150_c1_0"/>
    <junction id=":b150_7_0" type="internal" x="143.51" y="-0.89" incLanes=":b150_5_0 se_b150_1" intLanes=":b150_1_0 :b150_2_0 :b150_3_0 :b150_c0_0 :b150_c2_0"/>
    <junction id=":c130_6_0" type="internal" x="99.11" y="136.49" incLanes=":c130_1_0 c70_c130_1" intLanes=":c130_3_0 :c130_4_0 :c130_5_0 :c130_c0_0 :c130_c1_0"/>
    <junction id=":c130_7_0" type="internal" x="102.32" y="138.50" incLanes=":c130_2_0" intLanes=":c130_5_0 :c130_c0_0 :c130_c1_0"/>
    <junction id=":c130_8_0" type="internal" x="98.82" y="121.50" incLanes=":c130_3_0" intLanes=":c130_0_0 :c130_1_0 :c130_5_0 :c130_c1_0 :c130_c2_0"/>
    <junction id=":c130_9_0" type="internal" x="108.50" y="127.68" incLanes=":c130_4_0" intLanes=":c130_1_0 :c130_c1_0 :c130_c2_0"/>
    <junction id=":c70_6_0" type="internal" x="91.50" y="72.32" incLanes=":c70_0_0" intLanes=":c70_3_0 :c70_c0_0 :c70_c2_0"/>
    <junction id=":c70_7_0" type="internal" x="100.89" y="63.51" incLanes=":c70_3_0 c130_c70_1" intLanes=":c70_0_0 :c70_1_0 :c70_5_0 :c70_c1_0 :c70_c2_0"/>
    <junction id=":c70_8_0" type="internal" x="97.68" y="61.50" incLanes=":c70_4_0" intLanes=":c70_1_0 :c70_c1_0 :c70_c2_0"/>
    <junction id=":c70_9_0" type="internal" x="101.18" y="78.50" incLanes=":c70_5_0" intLanes=":c70_1_0 :c70_2_0 :c70_3_0 :c70_c0_0 :c70_c2_0"/>
    <junction id=":l70_6_0" type="internal" x="-0.89" y="76.49" incLanes=":l70_1_0 sw_l70_1" intLanes=":l70_3_0 :l70_4_0 :l70_5_0 :l70_c0_0 :l70_c1_0"/>
    <junction id=":l70_7_0" type="internal" x="8.50" y="67.68" incLanes=":l70_4_0" intLanes=":l70_1_0 :l70_c1_0 :l70_c2_0"/>
    <junction id=":m150_6_0" type="internal" x="156.49" y="130.89" incLanes=":m150_1_0 c130_m150_1" intLanes=":m150_3_0 :m150_4_0 :m150_5_0 :m150_c0_0 :m150_c1_0"/>
    <junction id=":m150_7_0" type="internal" x="147.68" y="121.50" incLanes=":m150_4_0" intLanes=":m150_1_0 :m150_c1_0 :m150_c2_0"/>
    <junction id=":m50_6_0" type="internal" x="52.32" y="78.50" incLanes=":m50_2_0" intLanes=":m50_5_0 :m50_c0_0 :m50_c1_0"/>
    <junction id=":m50_7_0" type="internal" x="43.51" y="69.11" incLanes=":m50_5_0 c70_m50_1" intLanes=":m50_1_0 :m50_2_0 :m50_3_0 :m50_c0_0 :m50_c2_0"/>
    <junction id=":r130_6_0" type="internal" x="191.50" y="132.32" incLanes=":r130_0_0" intLanes=":r130_3_0 :r130_c0_0 :r130_c2_0"/>
    <junction id=":r130_7_0" type="internal" x="200.89" y="123.51" incLanes=":r130_3_0 ne_r130_1" intLanes=":r130_0_0 :r130_1_0 :r130_5_0 :r130_c1_0 :r130_c2_0"/>
    <junction id=":t100_6_0" type="internal" x="106.49" y="200.89" incLanes=":t100_1_0 t50_t100_1" intLanes=":t100_3_0 :t100_4_0 :t100_5_0 :t100_c0_0 :t100_c1_0"/>
    <junction id=":t100_7_0" type="internal" x="97.68" y="191.50" incLanes=":t100_4_0" intLanes=":t100_1_0 :t100_c1_0 :t100_c2_0"/>
    <junction id=":t50_6_0" type="internal" x="56.49" y="200.89" incLanes=":t50_1_0 nw_t50_1" intLanes=":t50_3_0 :t50_4_0 :t50_5_0 :t50_c0_0 :t50_c1_0"/>
    <junction id=":t50_7_0" type="internal" x="47.68" y="191.50" incLanes=":t50_4_0" intLanes=":t50_1_0 :t50_c1_0 :t50_c2_0"/>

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
