<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":b100_0" function="internal">
        <lane id=":b100_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="98.25,14.50 97.45,8.92 95.06,4.94 91.08,2.55 89.50,2.32"/>
    </edge>
    <edge id=":b100_1" function="internal">
        <lane id=":b100_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="98.25,14.50 99.27,7.39 102.31,2.31 107.39,-0.73 110.50,-1.18"/>
    </edge>
    <edge id=":b100_6" function="internal">
        <lane id=":b100_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="89.50,2.32 85.50,1.75"/>
    </edge>
    <edge id=":b100_7" function="internal">
        <lane id=":b100_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="110.50,-1.18 114.50,-1.75"/>
    </edge>
    <edge id=":b100_2" function="internal">
        <lane id=":b100_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="114.50,1.75 108.92,2.55 104.94,4.94 102.55,8.92 102.32,10.50"/>
    </edge>
    <edge id=":b100_3" function="internal">
        <lane id=":b100_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="114.50,1.75 85.50,1.75"/>
    </edge>
    <edge id=":b100_8" function="internal">
        <lane id=":b100_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="102.32,10.50 101.75,14.50"/>
    </edge>
    <edge id=":b100_4" function="internal">
        <lane id=":b100_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="85.50,-1.75 114.50,-1.75"/>
    </edge>
    <edge id=":b100_5" function="internal">
        <lane id=":b100_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="85.50,-1.75 91.51,-0.89"/>
    </edge>
    <edge id=":b100_9" function="internal">
        <lane id=":b100_9_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="91.51,-0.89 92.61,-0.73 97.69,2.31 100.73,7.39 101.75,14.50"/>
    </edge>
    <edge id=":b100_c0" function="crossing" crossingEdges="b100_c70 c70_b100">
        <lane id=":b100_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,12.50 96.50,12.50" outlineShape="103.60,14.50 96.40,14.50 96.19,11.14 95.98,10.50 104.02,10.50 103.81,11.14"/>
    </edge>
    <edge id=":b100_c1" function="crossing" crossingEdges="b100_b150 b150_b100">
        <lane id=":b100_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="112.50,-3.50 112.50,3.50" outlineShape="114.50,-3.50 114.50,3.50 111.14,3.81 110.50,4.02 110.50,-3.50"/>
    </edge>
    <edge id=":b100_c2" function="crossing" crossingEdges="b100_b50 b50_b100">
        <lane id=":b100_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="87.50,3.50 87.50,-3.50" outlineShape="85.50,3.50 85.50,-3.50 89.50,-3.50 89.50,4.02 88.86,3.81"/>
    </edge>
    <edge id=":b100_w0" function="walkingarea">
        <lane id=":b100_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="85.50,3.50 85.50,5.50 94.50,14.50 96.50,14.50 96.19,11.14 95.28,8.39 93.75,6.25 91.61,4.72 88.86,3.81"/>
    </edge>
    <edge id=":b100_w1" function="walkingarea">
        <lane id=":b100_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="103.50,14.50 105.50,14.50 114.50,5.50 114.50,3.50 111.14,3.81 108.39,4.72 106.25,6.25 104.72,8.39 103.81,11.14"/>
    </edge>
    <edge id=":b100_w2" function="walkingarea">
        <lane id=":b100_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="110.50,-3.50 114.50,-3.50 114.50,-5.50 85.50,-5.50 85.50,-3.50 89.50,-3.50"/>
    </edge>
    <edge id=":b150_0" function="internal">
        <lane id=":b150_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="148.25,14.50 147.45,8.92 145.06,4.94 141.08,2.55 139.50,2.32"/>
    </edge>
    <edge id=":b150_1" function="internal">
        <lane id=":b150_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="148.25,14.50 149.27,7.39 152.31,2.31 157.39,-0.73 160.50,-1.18"/>
    </edge>
    <edge id=":b150_6" function="internal">
        <lane id=":b150_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="139.50,2.32 135.50,1.75"/>
    </edge>
    <edge id=":b150_7" function="internal">
        <lane id=":b150_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="160.50,-1.18 164.50,-1.75"/>
    </edge>
    <edge id=":b150_2" function="internal">
        <lane id=":b150_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="164.50,1.75 158.92,2.55 154.94,4.94 152.55,8.92 152.32,10.50"/>
    </edge>
    <edge id=":b150_3" function="internal">
        <lane id=":b150_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="164.50,1.75 135.50,1.75"/>
    </edge>
    <edge id=":b150_8" function="internal">
        <lane id=":b150_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="152.32,10.50 151.75,14.50"/>
    </edge>
    <edge id=":b150_4" function="internal">
        <lane id=":b150_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="135.50,-1.75 164.50,-1.75"/>
    </edge>
    <edge id=":b150_5" function="internal">
        <lane id=":b150_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="135.50,-1.75 141.51,-0.89"/>
    </edge>
    <edge id=":b150_9" function="internal">
        <lane id=":b150_9_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="141.51,-0.89 142.61,-0.73 147.69,2.31 150.73,7.39 151.75,14.50"/>
    </edge>
    <edge id=":b150_c0" function="crossing" crossingEdges="b150_m150 m150_b150">
        <lane id=":b150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="153.50,12.50 146.50,12.50" outlineShape="153.60,14.50 146.40,14.50 146.19,11.14 145.98,10.50 154.02,10.50 153.81,11.14"/>
    </edge>
    <edge id=":b150_c1" function="crossing" crossingEdges="b150_se se_b150">
        <lane id=":b150_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="162.50,-3.50 162.50,3.50" outlineShape="164.50,-3.50 164.50,3.60 164.50,3.50 161.14,3.81 160.50,4.02 160.50,-3.50"/>
    </edge>
    <edge id=":b150_c2" function="crossing" crossingEdges="b150_b100 b100_b150">
        <lane id=":b150_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="137.50,3.50 137.50,-3.50" outlineShape="135.50,3.50 135.50,-3.50 139.50,-3.50 139.50,4.02 138.86,3.81"/>
    </edge>
    <edge id=":b150_w0" function="walkingarea">
        <lane id=":b150_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="135.50,3.50 135.50,5.50 144.50,14.50 146.50,14.50 146.19,11.14 145.28,8.39 143.75,6.25 141.61,4.72 138.86,3.81"/>
    </edge>
    <edge id=":b150_w1" function="walkingarea">
        <lane id=":b150_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="153.50,14.50 155.50,14.50 164.50,5.50 164.50,3.50 161.14,3.81 158.39,4.72 156.25,6.25 154.72,8.39 153.81,11.14"/>
    </edge>
    <edge id=":b150_w2" function="walkingarea">
        <lane id=":b150_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="160.50,-3.50 164.50,-3.50 164.50,-5.50 135.50,-5.50 135.50,-3.50 139.50,-3.50"/>
    </edge>
    <edge id=":b50_0" function="internal">
        <lane id=":b50_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.50" shape="52.00,1.75 48.00,1.75"/>
    </edge>
    <edge id=":b50_1" function="internal">
        <lane id=":b50_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.50" shape="48.00,-1.75 52.00,-1.75"/>
    </edge>
    <edge id=":b50_c0" function="crossing" crossingEdges="b50_b100 b100_b50">
        <lane id=":b50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="50.00,-3.50 50.00,3.50" outlineShape="52.00,-3.50 52.00,3.50 48.00,5.50 52.00,5.50 52.00,3.60 48.00,3.50 48.00,-3.50"/>
    </edge>
    <edge id=":b50_w0" function="walkingarea">
        <lane id=":b50_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="48.00,3.50 48.00,5.50 52.00,5.50 52.00,3.50 48.00,3.50"/>
    </edge>
    <edge id=":b50_w1" function="walkingarea">
        <lane id=":b50_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="48.00,-3.50 52.00,-3.50 52.00,-5.50 48.00,-5.50 48.00,-3.50"/>
    </edge>
    <edge id=":c130_0" function="internal">
        <lane id=":c130_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="98.25,144.50 98.25,115.50"/>
    </edge>
    <edge id=":c130_1" function="internal">
        <lane id=":c130_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="98.25,144.50 99.11,138.49"/>
    </edge>
    <edge id=":c130_6" function="internal">
        <lane id=":c130_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="99.11,138.49 99.27,137.39 102.31,132.31 107.39,129.27 114.50,128.25"/>
    </edge>
    <edge id=":c130_2" function="internal">
        <lane id=":c130_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="114.50,131.75 108.92,132.55 104.94,134.94 102.55,138.92 102.32,140.50"/>
    </edge>
    <edge id=":c130_3" function="internal">
        <lane id=":c130_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="114.50,131.75 107.39,130.73 102.31,127.69 99.27,122.61 98.82,119.50"/>
    </edge>
    <edge id=":c130_7" function="internal">
        <lane id=":c130_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="102.32,140.50 101.75,144.50"/>
    </edge>
    <edge id=":c130_8" function="internal">
        <lane id=":c130_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="98.82,119.50 98.25,115.50"/>
    </edge>
    <edge id=":c130_4" function="internal">
        <lane id=":c130_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="101.75,115.50 102.55,121.08 104.94,125.06 108.92,127.45 110.50,127.68"/>
    </edge>
    <edge id=":c130_5" function="internal">
        <lane id=":c130_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="101.75,115.50 101.75,144.50"/>
    </edge>
    <edge id=":c130_9" function="internal">
        <lane id=":c130_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="110.50,127.68 114.50,128.25"/>
    </edge>
    <edge id=":c130_c0" function="crossing" crossingEdges="c130_t100 t100_c130">
        <lane id=":c130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,142.50 96.50,142.50" outlineShape="103.60,144.50 96.40,144.50 96.50,140.50 104.02,140.50 103.81,141.14"/>
    </edge>
    <edge id=":c130_c1" function="crossing" crossingEdges="c130_m150 m150_c130">
        <lane id=":c130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="112.50,126.50 112.50,133.50" outlineShape="114.50,126.40 114.50,133.60 111.14,133.81 110.50,134.02 110.50,125.98 111.14,126.19"/>
    </edge>
    <edge id=":c130_c2" function="crossing" crossingEdges="c130_c70 c70_c130">
        <lane id=":c130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,117.50 103.50,117.50" outlineShape="96.40,115.50 103.60,115.50 103.81,118.86 104.02,119.50 96.50,119.50"/>
    </edge>
    <edge id=":c130_w0" function="walkingarea">
        <lane id=":c130_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="96.50,119.50 96.50,115.50 94.50,115.50 94.50,144.50 96.50,144.50 96.50,140.50"/>
    </edge>
    <edge id=":c130_w1" function="walkingarea">
        <lane id=":c130_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="103.50,144.50 105.50,144.50 114.50,135.50 114.50,133.50 111.14,133.81 108.39,134.72 106.25,136.25 104.72,138.39 103.81,141.14"/>
    </edge>
    <edge id=":c130_w2" function="walkingarea">
        <lane id=":c130_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="114.50,126.50 114.50,124.50 105.50,115.50 103.50,115.50 103.81,118.86 104.72,121.61 106.25,123.75 108.39,125.28 111.14,126.19"/>
    </edge>
    <edge id=":c70_0" function="internal">
        <lane id=":c70_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="98.25,84.50 97.45,78.92 95.06,74.94 91.08,72.55 89.50,72.32"/>
    </edge>
    <edge id=":c70_1" function="internal">
        <lane id=":c70_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="98.25,84.50 98.25,55.50"/>
    </edge>
    <edge id=":c70_6" function="internal">
        <lane id=":c70_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="89.50,72.32 85.50,71.75"/>
    </edge>
    <edge id=":c70_2" function="internal">
        <lane id=":c70_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="101.75,55.50 101.75,84.50"/>
    </edge>
    <edge id=":c70_3" function="internal">
        <lane id=":c70_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="101.75,55.50 100.89,61.51"/>
    </edge>
    <edge id=":c70_7" function="internal">
        <lane id=":c70_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="100.89,61.51 100.73,62.61 97.69,67.69 92.61,70.73 85.50,71.75"/>
    </edge>
    <edge id=":c70_4" function="internal">
        <lane id=":c70_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="85.50,68.25 91.08,67.45 95.06,65.06 97.45,61.08 97.68,59.50"/>
    </edge>
    <edge id=":c70_5" function="internal">
        <lane id=":c70_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="85.50,68.25 92.61,69.27 97.69,72.31 100.73,77.39 101.18,80.50"/>
    </edge>
    <edge id=":c70_8" function="internal">
        <lane id=":c70_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="97.68,59.50 98.25,55.50"/>
    </edge>
    <edge id=":c70_9" function="internal">
        <lane id=":c70_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="101.18,80.50 101.75,84.50"/>
    </edge>
    <edge id=":c70_c0" function="crossing" crossingEdges="c70_c130 c130_c70">
        <lane id=":c70_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,82.50 96.50,82.50" outlineShape="103.60,84.50 96.40,84.50 96.19,81.14 95.98,80.50 103.50,80.50"/>
    </edge>
    <edge id=":c70_c1" function="crossing" crossingEdges="c70_b100 b100_c70">
        <lane id=":c70_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,57.50 103.50,57.50" outlineShape="96.40,55.50 103.60,55.50 103.50,59.50 95.98,59.50 96.19,58.86"/>
    </edge>
    <edge id=":c70_c2" function="crossing" crossingEdges="c70_m50 m50_c70">
        <lane id=":c70_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="87.50,73.50 87.50,66.50" outlineShape="85.50,73.60 85.50,66.40 88.86,66.19 89.50,65.98 89.50,74.02 88.86,73.81"/>
    </edge>
    <edge id=":c70_w0" function="walkingarea">
        <lane id=":c70_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="85.50,73.50 85.50,75.50 94.50,84.50 96.50,84.50 96.19,81.14 95.28,78.39 93.75,76.25 91.61,74.72 88.86,73.81"/>
    </edge>
    <edge id=":c70_w1" function="walkingarea">
        <lane id=":c70_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="103.50,80.50 103.50,84.50 105.50,84.50 105.50,55.50 103.50,55.50 103.50,59.50"/>
    </edge>
    <edge id=":c70_w2" function="walkingarea">
        <lane id=":c70_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="96.50,55.50 94.50,55.50 85.50,64.50 85.50,66.50 88.86,66.19 91.61,65.28 93.75,63.75 95.28,61.61 96.19,58.86"/>
    </edge>
    <edge id=":l70_0" function="internal">
        <lane id=":l70_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="-1.75,84.50 -1.75,55.50"/>
    </edge>
    <edge id=":l70_1" function="internal">
        <lane id=":l70_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="-1.75,84.50 -0.89,78.49"/>
    </edge>
    <edge id=":l70_6" function="internal">
        <lane id=":l70_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="-0.89,78.49 -0.73,77.39 2.31,72.31 7.39,69.27 14.50,68.25"/>
    </edge>
    <edge id=":l70_2" function="internal">
        <lane id=":l70_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="14.50,71.75 8.92,72.55 4.94,74.94 2.55,78.92 2.32,80.50"/>
    </edge>
    <edge id=":l70_3" function="internal">
        <lane id=":l70_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="14.50,71.75 7.39,70.73 2.31,67.69 -0.73,62.61 -1.18,59.50"/>
    </edge>
    <edge id=":l70_7" function="internal">
        <lane id=":l70_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="2.32,80.50 1.75,84.50"/>
    </edge>
    <edge id=":l70_8" function="internal">
        <lane id=":l70_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="-1.18,59.50 -1.75,55.50"/>
    </edge>
    <edge id=":l70_4" function="internal">
        <lane id=":l70_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="1.75,55.50 2.55,61.08 4.94,65.06 8.92,67.45 10.50,67.68"/>
    </edge>
    <edge id=":l70_5" function="internal">
        <lane id=":l70_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="1.75,55.50 1.75,84.50"/>
    </edge>
    <edge id=":l70_9" function="internal">
        <lane id=":l70_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="10.50,67.68 14.50,68.25"/>
    </edge>
    <edge id=":l70_c0" function="crossing" crossingEdges="l70_nw nw_l70">
        <lane id=":l70_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,82.50 -3.50,82.50" outlineShape="3.50,84.50 -3.50,84.50 -3.50,80.50 4.02,80.50 3.81,81.14"/>
    </edge>
    <edge id=":l70_c1" function="crossing" crossingEdges="l70_m50 m50_l70">
        <lane id=":l70_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="12.50,66.50 12.50,73.50" outlineShape="14.50,66.40 14.50,73.60 11.14,73.81 10.50,74.02 10.50,65.98 11.14,66.19"/>
    </edge>
    <edge id=":l70_c2" function="crossing" crossingEdges="l70_sw sw_l70">
        <lane id=":l70_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,57.50 3.50,57.50" outlineShape="-3.50,55.50 3.60,55.50 3.50,55.50 3.81,58.86 4.02,59.50 -3.50,59.50"/>
    </edge>
    <edge id=":l70_w0" function="walkingarea">
        <lane id=":l70_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="-3.50,59.50 -3.50,55.50 -5.50,55.50 -5.50,84.50 -3.50,84.50 -3.50,80.50"/>
    </edge>
    <edge id=":l70_w1" function="walkingarea">
        <lane id=":l70_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="3.50,84.50 5.50,84.50 14.50,75.50 14.50,73.50 11.14,73.81 8.39,74.72 6.25,76.25 4.72,78.39 3.81,81.14"/>
    </edge>
    <edge id=":l70_w2" function="walkingarea">
        <lane id=":l70_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="14.50,66.50 14.50,64.50 5.50,55.50 3.50,55.50 3.81,58.86 4.72,61.61 6.25,63.75 8.39,65.28 11.14,66.19"/>
    </edge>
    <edge id=":m150_0" function="internal">
        <lane id=":m150_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="164.50,131.75 135.50,131.75"/>
    </edge>
    <edge id=":m150_1" function="internal">
        <lane id=":m150_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="164.50,131.75 158.49,130.89"/>
    </edge>
    <edge id=":m150_6" function="internal">
        <lane id=":m150_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="158.49,130.89 157.39,130.73 152.31,127.69 149.27,122.61 148.25,115.50"/>
    </edge>
    <edge id=":m150_2" function="internal">
        <lane id=":m150_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="151.75,115.50 152.55,121.08 154.94,125.06 158.92,127.45 164.50,128.25"/>
    </edge>
    <edge id=":m150_3" function="internal">
        <lane id=":m150_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="151.75,115.50 150.73,122.61 147.69,127.69 142.61,130.73 135.50,131.75"/>
    </edge>
    <edge id=":m150_4" function="internal">
        <lane id=":m150_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="135.50,128.25 141.08,127.45 145.06,125.06 147.45,121.08 147.68,119.50"/>
    </edge>
    <edge id=":m150_5" function="internal">
        <lane id=":m150_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="135.50,128.25 164.50,128.25"/>
    </edge>
    <edge id=":m150_7" function="internal">
        <lane id=":m150_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="147.68,119.50 148.25,115.50"/>
    </edge>
    <edge id=":m150_c0" function="crossing" crossingEdges="m150_r130 r130_m150">
        <lane id=":m150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="162.50,126.50 162.50,133.50" outlineShape="164.50,126.40 164.50,133.60 160.50,133.50 160.50,125.98 161.14,126.19"/>
    </edge>
    <edge id=":m150_c1" function="crossing" crossingEdges="m150_b150 b150_m150">
        <lane id=":m150_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="146.50,117.50 153.50,117.50" outlineShape="146.40,115.50 153.60,115.50 153.81,118.86 154.02,119.50 145.98,119.50 146.19,118.86"/>
    </edge>
    <edge id=":m150_c2" function="crossing" crossingEdges="m150_c130 c130_m150">
        <lane id=":m150_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="137.50,133.50 137.50,126.50" outlineShape="135.50,133.60 135.50,126.40 138.86,126.19 139.50,125.98 139.50,133.50"/>
    </edge>
    <edge id=":m150_w0" function="walkingarea">
        <lane id=":m150_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="139.50,133.50 135.50,133.50 135.50,135.50 164.50,135.50 164.50,133.50 160.50,133.50"/>
    </edge>
    <edge id=":m150_w1" function="walkingarea">
        <lane id=":m150_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="164.50,126.50 164.50,124.50 155.50,115.50 153.50,115.50 153.81,118.86 154.72,121.61 156.25,123.75 158.39,125.28 161.14,126.19"/>
    </edge>
    <edge id=":m150_w2" function="walkingarea">
        <lane id=":m150_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="146.50,115.50 144.50,115.50 135.50,124.50 135.50,126.50 138.86,126.19 141.61,125.28 143.75,123.75 145.28,121.61 146.19,118.86"/>
    </edge>
    <edge id=":m50_0" function="internal">
        <lane id=":m50_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="48.25,84.50 47.45,78.92 45.06,74.94 41.08,72.55 35.50,71.75"/>
    </edge>
    <edge id=":m50_1" function="internal">
        <lane id=":m50_1_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="48.25,84.50 49.27,77.39 52.31,72.31 57.39,69.27 64.50,68.25"/>
    </edge>
    <edge id=":m50_2" function="internal">
        <lane id=":m50_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="64.50,71.75 58.92,72.55 54.94,74.94 52.55,78.92 52.32,80.50"/>
    </edge>
    <edge id=":m50_3" function="internal">
        <lane id=":m50_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="64.50,71.75 35.50,71.75"/>
    </edge>
    <edge id=":m50_6" function="internal">
        <lane id=":m50_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="52.32,80.50 51.75,84.50"/>
    </edge>
    <edge id=":m50_4" function="internal">
        <lane id=":m50_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="35.50,68.25 64.50,68.25"/>
    </edge>
    <edge id=":m50_5" function="internal">
        <lane id=":m50_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="35.50,68.25 41.51,69.11"/>
    </edge>
    <edge id=":m50_7" function="internal">
        <lane id=":m50_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="41.51,69.11 42.61,69.27 47.69,72.31 50.73,77.39 51.75,84.50"/>
    </edge>
    <edge id=":m50_c0" function="crossing" crossingEdges="m50_t50 t50_m50">
        <lane id=":m50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="53.50,82.50 46.50,82.50" outlineShape="53.50,84.50 46.50,84.50 46.19,81.14 45.98,80.50 54.02,80.50 53.81,81.14"/>
    </edge>
    <edge id=":m50_c1" function="crossing" crossingEdges="m50_c70 c70_m50">
        <lane id=":m50_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="62.50,66.50 62.50,73.50" outlineShape="64.50,66.40 64.50,73.60 61.14,73.81 60.50,74.02 60.50,66.50"/>
    </edge>
    <edge id=":m50_c2" function="crossing" crossingEdges="m50_l70 l70_m50">
        <lane id=":m50_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="37.50,73.50 37.50,66.50" outlineShape="35.50,73.60 35.50,66.40 39.50,66.50 39.50,74.02 38.86,73.81"/>
    </edge>
    <edge id=":m50_w0" function="walkingarea">
        <lane id=":m50_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="35.50,73.50 35.50,75.50 44.50,84.50 46.50,84.50 46.19,81.14 45.28,78.39 43.75,76.25 41.61,74.72 38.86,73.81"/>
    </edge>
    <edge id=":m50_w1" function="walkingarea">
        <lane id=":m50_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="53.50,84.50 55.50,84.50 64.50,75.50 64.50,73.50 61.14,73.81 58.39,74.72 56.25,76.25 54.72,78.39 53.81,81.14"/>
    </edge>
    <edge id=":m50_w2" function="walkingarea">
        <lane id=":m50_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="60.50,66.50 64.50,66.50 64.50,64.50 35.50,64.50 35.50,66.50 39.50,66.50"/>
    </edge>
    <edge id=":ne.r130_0" function="internal">
        <lane id=":ne.r130_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="201.75,185.73 201.75,185.94 201.75,186.09 201.74,186.23 201.71,186.44"/>
    </edge>
    <edge id=":ne.r130_1" function="internal">
        <lane id=":ne.r130_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="198.23,186.10 198.24,185.99 198.25,185.91 198.25,185.84 198.25,185.73"/>
    </edge>
    <edge id=":ne.r130_c0" function="crossing" crossingEdges="ne_r130 r130_ne">
        <lane id=":ne.r130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,187.73 203.50,187.73" outlineShape="196.40,185.73 203.60,185.73 205.45,186.81 205.47,186.58 205.48,186.41 205.49,186.27 205.50,186.13 205.50,185.96 205.50,185.73 203.60,185.73 203.50,189.73 196.50,189.73 194.89,185.77 196.49,185.93 196.50,185.80"/>
    </edge>
    <edge id=":ne.r130_w0" function="walkingarea">
        <lane id=":ne.r130_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="203.46,186.61 205.45,186.81 205.47,186.58 205.48,186.41 205.49,186.27 205.50,186.13 205.50,185.96 205.50,185.73 203.50,185.73 203.50,185.92 203.50,186.06 203.49,186.17 203.49,186.29 203.47,186.43"/>
    </edge>
    <edge id=":ne.r130_w1" function="walkingarea">
        <lane id=":ne.r130_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="196.50,185.73 194.50,185.73 196.49,185.93 196.49,185.88 196.50,185.85 196.50,185.83 196.50,185.80 196.50,185.77"/>
    </edge>
    <edge id=":ne.t150_0" function="internal">
        <lane id=":ne.t150_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="186.44,201.71 186.23,201.74 186.09,201.75 185.94,201.75 185.73,201.75"/>
    </edge>
    <edge id=":ne.t150_1" function="internal">
        <lane id=":ne.t150_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="185.73,198.25 185.84,198.25 185.91,198.25 185.99,198.24 186.10,198.23"/>
    </edge>
    <edge id=":ne.t150_c0" function="crossing" crossingEdges="ne.t150.r130 ne.r130.t150">
        <lane id=":ne.t150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="183.94,196.69 184.62,203.65" outlineShape="185.93,196.49 186.61,203.46 185.73,205.50 185.96,205.50 186.13,205.50 186.27,205.49 186.41,205.48 186.58,205.47 186.81,205.45 186.62,203.56 182.63,203.85 181.94,196.88 185.73,194.89 185.73,196.50"/>
    </edge>
    <edge id=":ne.t150_w0" function="walkingarea">
        <lane id=":ne.t150_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="185.73,203.50 185.73,205.50 185.96,205.50 186.13,205.50 186.27,205.49 186.41,205.48 186.58,205.47 186.81,205.45 186.61,203.46 186.43,203.47 186.29,203.49 186.17,203.49 186.06,203.50 185.92,203.50"/>
    </edge>
    <edge id=":ne.t150_w1" function="walkingarea">
        <lane id=":ne.t150_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="185.93,196.49 185.73,194.50 185.73,196.50 185.77,196.50 185.80,196.50 185.83,196.50 185.85,196.50 185.88,196.49"/>
    </edge>
    <edge id=":nw.l70_0" function="internal">
        <lane id=":nw.l70_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="-1.71,186.44 -1.74,186.23 -1.75,186.09 -1.75,185.94 -1.75,185.73"/>
    </edge>
    <edge id=":nw.l70_1" function="internal">
        <lane id=":nw.l70_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="1.75,185.73 1.75,185.84 1.75,185.91 1.76,185.99 1.77,186.10"/>
    </edge>
    <edge id=":nw.l70_c0" function="crossing" crossingEdges="nw.l70.t50 nw.t50.l70">
        <lane id=":nw.l70_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.31,183.94 -3.65,184.62" outlineShape="3.51,185.93 -3.46,186.61 -5.50,185.73 -5.50,185.96 -5.50,186.13 -5.49,186.27 -5.48,186.41 -5.47,186.58 -5.45,186.81 -3.56,186.62 -3.85,182.63 3.12,181.94 5.11,185.73 3.50,185.73"/>
    </edge>
    <edge id=":nw.l70_w0" function="walkingarea">
        <lane id=":nw.l70_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="-3.50,185.73 -5.50,185.73 -5.50,185.96 -5.50,186.13 -5.49,186.27 -5.48,186.41 -5.47,186.58 -5.45,186.81 -3.46,186.61 -3.47,186.43 -3.49,186.29 -3.49,186.17 -3.50,186.06 -3.50,185.92"/>
    </edge>
    <edge id=":nw.l70_w1" function="walkingarea">
        <lane id=":nw.l70_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="3.51,185.93 5.50,185.73 3.50,185.73 3.50,185.77 3.50,185.80 3.50,185.83 3.50,185.85 3.51,185.88"/>
    </edge>
    <edge id=":nw.t50_0" function="internal">
        <lane id=":nw.t50_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="14.27,201.75 14.06,201.75 13.91,201.75 13.77,201.74 13.56,201.71"/>
    </edge>
    <edge id=":nw.t50_1" function="internal">
        <lane id=":nw.t50_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="13.90,198.23 14.01,198.24 14.09,198.25 14.16,198.25 14.27,198.25"/>
    </edge>
    <edge id=":nw.t50_c0" function="crossing" crossingEdges="nw_t50 t50_nw">
        <lane id=":nw.t50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="12.27,196.50 12.27,203.50" outlineShape="14.27,196.40 14.27,203.60 13.19,205.45 13.42,205.47 13.59,205.48 13.73,205.49 13.87,205.50 14.04,205.50 14.27,205.50 14.27,203.60 10.27,203.50 10.27,196.50 14.23,194.89 14.07,196.49 14.20,196.50"/>
    </edge>
    <edge id=":nw.t50_w0" function="walkingarea">
        <lane id=":nw.t50_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="13.39,203.46 13.19,205.45 13.42,205.47 13.59,205.48 13.73,205.49 13.87,205.50 14.04,205.50 14.27,205.50 14.27,203.50 14.08,203.50 13.94,203.50 13.83,203.49 13.71,203.49 13.57,203.47"/>
    </edge>
    <edge id=":nw.t50_w1" function="walkingarea">
        <lane id=":nw.t50_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="14.27,196.50 14.27,194.50 14.07,196.49 14.12,196.49 14.15,196.50 14.17,196.50 14.20,196.50 14.23,196.50"/>
    </edge>
    <edge id=":r130_0" function="internal">
        <lane id=":r130_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="198.25,144.50 197.45,138.92 195.06,134.94 191.08,132.55 189.50,132.32"/>
    </edge>
    <edge id=":r130_1" function="internal">
        <lane id=":r130_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="198.25,144.50 198.25,115.50"/>
    </edge>
    <edge id=":r130_6" function="internal">
        <lane id=":r130_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="189.50,132.32 185.50,131.75"/>
    </edge>
    <edge id=":r130_2" function="internal">
        <lane id=":r130_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="201.75,115.50 201.75,144.50"/>
    </edge>
    <edge id=":r130_3" function="internal">
        <lane id=":r130_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="201.75,115.50 200.89,121.51"/>
    </edge>
    <edge id=":r130_7" function="internal">
        <lane id=":r130_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="200.89,121.51 200.73,122.61 197.69,127.69 192.61,130.73 185.50,131.75"/>
    </edge>
    <edge id=":r130_4" function="internal">
        <lane id=":r130_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="185.50,128.25 191.08,127.45 195.06,125.06 197.45,121.08 197.68,119.50"/>
    </edge>
    <edge id=":r130_5" function="internal">
        <lane id=":r130_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="185.50,128.25 192.61,129.27 197.69,132.31 200.73,137.39 201.18,140.50"/>
    </edge>
    <edge id=":r130_8" function="internal">
        <lane id=":r130_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="197.68,119.50 198.25,115.50"/>
    </edge>
    <edge id=":r130_9" function="internal">
        <lane id=":r130_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="201.18,140.50 201.75,144.50"/>
    </edge>
    <edge id=":r130_c0" function="crossing" crossingEdges="r130_ne ne_r130">
        <lane id=":r130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,142.50 196.50,142.50" outlineShape="203.60,144.50 196.40,144.50 196.19,141.14 195.98,140.50 203.50,140.50"/>
    </edge>
    <edge id=":r130_c1" function="crossing" crossingEdges="r130_se se_r130">
        <lane id=":r130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,117.50 203.50,117.50" outlineShape="196.40,115.50 203.60,115.50 203.50,119.50 195.98,119.50 196.19,118.86"/>
    </edge>
    <edge id=":r130_c2" function="crossing" crossingEdges="r130_m150 m150_r130">
        <lane id=":r130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="187.50,133.50 187.50,126.50" outlineShape="185.50,133.60 185.50,126.40 188.86,126.19 189.50,125.98 189.50,134.02 188.86,133.81"/>
    </edge>
    <edge id=":r130_w0" function="walkingarea">
        <lane id=":r130_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="185.50,133.50 185.50,135.50 194.50,144.50 196.50,144.50 196.19,141.14 195.28,138.39 193.75,136.25 191.61,134.72 188.86,133.81"/>
    </edge>
    <edge id=":r130_w1" function="walkingarea">
        <lane id=":r130_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="203.50,140.50 203.50,144.50 205.50,144.50 205.50,115.50 203.50,115.50 203.50,119.50"/>
    </edge>
    <edge id=":r130_w2" function="walkingarea">
        <lane id=":r130_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="196.50,115.50 194.50,115.50 185.50,124.50 185.50,126.50 188.86,126.19 191.61,125.28 193.75,123.75 195.28,121.61 196.19,118.86"/>
    </edge>
    <edge id=":se.b150_0" function="internal">
        <lane id=":se.b150_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="186.10,1.77 185.99,1.76 185.91,1.75 185.84,1.75 185.73,1.75"/>
    </edge>
    <edge id=":se.b150_1" function="internal">
        <lane id=":se.b150_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="185.73,-1.75 185.94,-1.75 186.09,-1.75 186.23,-1.74 186.44,-1.71"/>
    </edge>
    <edge id=":se.b150_c0" function="crossing" crossingEdges="se.b150.r130 se.r130.b150">
        <lane id=":se.b150_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="184.62,-3.65 183.94,3.31" outlineShape="186.61,-3.46 185.93,3.51 185.73,5.11 185.73,5.50 185.93,3.51 181.94,3.12 182.63,-3.85 185.73,-5.50 185.73,-3.50 185.92,-3.50 186.06,-3.50 186.17,-3.49 186.29,-3.49 186.43,-3.47"/>
    </edge>
    <edge id=":se.b150_w0" function="walkingarea">
        <lane id=":se.b150_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="185.73,3.50 185.73,5.50 185.93,3.51 185.88,3.51 185.85,3.50 185.83,3.50 185.80,3.50 185.77,3.50"/>
    </edge>
    <edge id=":se.b150_w1" function="walkingarea">
        <lane id=":se.b150_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="186.61,-3.46 186.81,-5.45 186.58,-5.47 186.41,-5.48 186.27,-5.49 186.13,-5.50 185.96,-5.50 185.73,-5.50 185.73,-3.50 185.92,-3.50 186.06,-3.50 186.17,-3.49 186.29,-3.49 186.43,-3.47"/>
    </edge>
    <edge id=":se.r130_0" function="internal">
        <lane id=":se.r130_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="198.25,14.27 198.25,14.16 198.25,14.09 198.24,14.01 198.23,13.90"/>
    </edge>
    <edge id=":se.r130_1" function="internal">
        <lane id=":se.r130_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="201.71,13.56 201.74,13.77 201.75,13.91 201.75,14.06 201.75,14.27"/>
    </edge>
    <edge id=":se.r130_c0" function="crossing" crossingEdges="se_r130 r130_se">
        <lane id=":se.r130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,12.27 196.50,12.27" outlineShape="203.60,14.27 196.40,14.27 194.89,14.23 194.50,14.27 196.50,14.27 196.50,10.27 203.50,10.27 205.45,13.19 203.46,13.39 203.47,13.57 203.49,13.71 203.49,13.83 203.50,13.94 203.50,14.08"/>
    </edge>
    <edge id=":se.r130_w0" function="walkingarea">
        <lane id=":se.r130_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="196.49,14.07 194.50,14.27 196.50,14.27 196.50,14.23 196.50,14.20 196.50,14.17 196.50,14.15 196.49,14.12"/>
    </edge>
    <edge id=":se.r130_w1" function="walkingarea">
        <lane id=":se.r130_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="203.50,14.27 205.50,14.27 205.50,14.04 205.50,13.87 205.49,13.73 205.48,13.59 205.47,13.42 205.45,13.19 203.46,13.39 203.47,13.57 203.49,13.71 203.49,13.83 203.50,13.94 203.50,14.08"/>
    </edge>
    <edge id=":sw.b50_0" function="internal">
        <lane id=":sw.b50_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="14.27,1.75 14.16,1.75 14.09,1.75 14.01,1.76 13.90,1.77"/>
    </edge>
    <edge id=":sw.b50_1" function="internal">
        <lane id=":sw.b50_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="13.56,-1.71 13.77,-1.74 13.91,-1.75 14.06,-1.75 14.27,-1.75"/>
    </edge>
    <edge id=":sw.b50_c0" function="crossing" crossingEdges="sw_b50 b50_sw">
        <lane id=":sw.b50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="12.27,-3.50 12.27,3.50" outlineShape="14.27,-3.50 14.27,3.50 14.23,5.11 14.27,5.50 14.27,3.50 10.27,3.50 10.27,-3.50 13.19,-5.45 13.39,-3.46 13.57,-3.47 13.71,-3.49 13.83,-3.49 13.94,-3.50 14.08,-3.50"/>
    </edge>
    <edge id=":sw.b50_w0" function="walkingarea">
        <lane id=":sw.b50_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="14.07,3.51 14.27,5.50 14.27,3.50 14.23,3.50 14.20,3.50 14.17,3.50 14.15,3.50 14.12,3.51"/>
    </edge>
    <edge id=":sw.b50_w1" function="walkingarea">
        <lane id=":sw.b50_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="14.27,-3.50 14.27,-5.50 14.04,-5.50 13.87,-5.50 13.73,-5.49 13.59,-5.48 13.42,-5.47 13.19,-5.45 13.39,-3.46 13.57,-3.47 13.71,-3.49 13.83,-3.49 13.94,-3.50 14.08,-3.50"/>
    </edge>
    <edge id=":sw.l70_0" function="internal">
        <lane id=":sw.l70_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="-1.75,14.27 -1.75,14.06 -1.75,13.91 -1.74,13.77 -1.71,13.56"/>
    </edge>
    <edge id=":sw.l70_1" function="internal">
        <lane id=":sw.l70_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="1.77,13.90 1.76,14.01 1.75,14.09 1.75,14.16 1.75,14.27"/>
    </edge>
    <edge id=":sw.l70_c0" function="crossing" crossingEdges="sw_l70 l70_sw">
        <lane id=":sw.l70_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,12.27 -3.50,12.27" outlineShape="3.50,14.27 -3.50,14.27 -5.45,13.19 -5.47,13.42 -5.48,13.59 -5.49,13.73 -5.50,13.87 -5.50,14.04 -5.50,14.27 -3.50,14.27 -3.50,10.27 3.50,10.27 5.11,14.23 3.51,14.07"/>
    </edge>
    <edge id=":sw.l70_w0" function="walkingarea">
        <lane id=":sw.l70_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="-3.46,13.39 -5.45,13.19 -5.47,13.42 -5.48,13.59 -5.49,13.73 -5.50,13.87 -5.50,14.04 -5.50,14.27 -3.50,14.27 -3.50,14.08 -3.50,13.94 -3.49,13.83 -3.49,13.71 -3.47,13.57"/>
    </edge>
    <edge id=":sw.l70_w1" function="walkingarea">
        <lane id=":sw.l70_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="3.50,14.27 5.50,14.27 3.51,14.07 3.51,14.12 3.50,14.15 3.50,14.17 3.50,14.20 3.50,14.23"/>
    </edge>
    <edge id=":t100_0" function="internal">
        <lane id=":t100_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="114.50,201.75 85.50,201.75"/>
    </edge>
    <edge id=":t100_1" function="internal">
        <lane id=":t100_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="114.50,201.75 108.49,200.89"/>
    </edge>
    <edge id=":t100_6" function="internal">
        <lane id=":t100_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="108.49,200.89 107.39,200.73 102.31,197.69 99.27,192.61 98.25,185.50"/>
    </edge>
    <edge id=":t100_2" function="internal">
        <lane id=":t100_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="101.75,185.50 102.55,191.08 104.94,195.06 108.92,197.45 110.50,197.68"/>
    </edge>
    <edge id=":t100_3" function="internal">
        <lane id=":t100_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="101.75,185.50 100.73,192.61 97.69,197.69 92.61,200.73 89.50,201.18"/>
    </edge>
    <edge id=":t100_7" function="internal">
        <lane id=":t100_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="110.50,197.68 114.50,198.25"/>
    </edge>
    <edge id=":t100_8" function="internal">
        <lane id=":t100_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="89.50,201.18 85.50,201.75"/>
    </edge>
    <edge id=":t100_4" function="internal">
        <lane id=":t100_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="85.50,198.25 91.08,197.45 95.06,195.06 97.45,191.08 97.68,189.50"/>
    </edge>
    <edge id=":t100_5" function="internal">
        <lane id=":t100_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="85.50,198.25 114.50,198.25"/>
    </edge>
    <edge id=":t100_9" function="internal">
        <lane id=":t100_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="97.68,189.50 98.25,185.50"/>
    </edge>
    <edge id=":t100_c0" function="crossing" crossingEdges="t100_t150 t150_t100">
        <lane id=":t100_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="112.50,196.50 112.50,203.50" outlineShape="114.50,196.40 114.50,203.60 110.50,203.50 110.50,195.98 111.14,196.19"/>
    </edge>
    <edge id=":t100_c1" function="crossing" crossingEdges="t100_c130 c130_t100">
        <lane id=":t100_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,187.50 103.50,187.50" outlineShape="96.40,185.50 103.60,185.50 103.81,188.86 104.02,189.50 95.98,189.50 96.19,188.86"/>
    </edge>
    <edge id=":t100_c2" function="crossing" crossingEdges="t100_t50 t50_t100">
        <lane id=":t100_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="87.50,203.50 87.50,196.50" outlineShape="85.50,203.60 85.50,196.40 88.86,196.19 89.50,195.98 89.50,203.50"/>
    </edge>
    <edge id=":t100_w0" function="walkingarea">
        <lane id=":t100_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="89.50,203.50 85.50,203.50 85.50,205.50 114.50,205.50 114.50,203.50 110.50,203.50"/>
    </edge>
    <edge id=":t100_w1" function="walkingarea">
        <lane id=":t100_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="114.50,196.50 114.50,194.50 105.50,185.50 103.50,185.50 103.81,188.86 104.72,191.61 106.25,193.75 108.39,195.28 111.14,196.19"/>
    </edge>
    <edge id=":t100_w2" function="walkingarea">
        <lane id=":t100_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="96.50,185.50 94.50,185.50 85.50,194.50 85.50,196.50 88.86,196.19 91.61,195.28 93.75,193.75 95.28,191.61 96.19,188.86"/>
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
        <lane id=":t50_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="64.50,201.75 35.50,201.75"/>
    </edge>
    <edge id=":t50_1" function="internal">
        <lane id=":t50_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="64.50,201.75 58.49,200.89"/>
    </edge>
    <edge id=":t50_6" function="internal">
        <lane id=":t50_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="58.49,200.89 57.39,200.73 52.31,197.69 49.27,192.61 48.25,185.50"/>
    </edge>
    <edge id=":t50_2" function="internal">
        <lane id=":t50_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="51.75,185.50 52.55,191.08 54.94,195.06 58.92,197.45 60.50,197.68"/>
    </edge>
    <edge id=":t50_3" function="internal">
        <lane id=":t50_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="51.75,185.50 50.73,192.61 47.69,197.69 42.61,200.73 39.50,201.18"/>
    </edge>
    <edge id=":t50_7" function="internal">
        <lane id=":t50_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="60.50,197.68 64.50,198.25"/>
    </edge>
    <edge id=":t50_8" function="internal">
        <lane id=":t50_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="39.50,201.18 35.50,201.75"/>
    </edge>
    <edge id=":t50_4" function="internal">
        <lane id=":t50_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="35.50,198.25 41.08,197.45 45.06,195.06 47.45,191.08 47.68,189.50"/>
    </edge>
    <edge id=":t50_5" function="internal">
        <lane id=":t50_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="35.50,198.25 64.50,198.25"/>
    </edge>
    <edge id=":t50_9" function="internal">
        <lane id=":t50_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="47.68,189.50 48.25,185.50"/>
    </edge>
    <edge id=":t50_c0" function="crossing" crossingEdges="t50_t100 t100_t50">
        <lane id=":t50_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="62.50,196.50 62.50,203.50" outlineShape="64.50,196.40 64.50,203.60 60.50,203.50 60.50,195.98 61.14,196.19"/>
    </edge>
    <edge id=":t50_c1" function="crossing" crossingEdges="t50_m50 m50_t50">
        <lane id=":t50_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="46.50,187.50 53.50,187.50" outlineShape="46.50,185.50 53.50,185.50 53.81,188.86 54.02,189.50 45.98,189.50 46.19,188.86"/>
    </edge>
    <edge id=":t50_c2" function="crossing" crossingEdges="t50_nw nw_t50">
        <lane id=":t50_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="37.50,203.50 37.50,196.50" outlineShape="35.50,203.60 35.50,196.40 38.86,196.19 39.50,195.98 39.50,203.50"/>
    </edge>
    <edge id=":t50_w0" function="walkingarea">
        <lane id=":t50_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="39.50,203.50 35.50,203.50 35.50,205.50 64.50,205.50 64.50,203.50 60.50,203.50"/>
    </edge>
    <edge id=":t50_w1" function="walkingarea">
        <lane id=":t50_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="64.50,196.50 64.50,194.50 55.50,185.50 53.50,185.50 53.81,188.86 54.72,191.61 56.25,193.75 58.39,195.28 61.14,196.19"/>
    </edge>
    <edge id=":t50_w2" function="walkingarea">
        <lane id=":t50_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="46.50,185.50 44.50,185.50 35.50,194.50 35.50,196.50 38.86,196.19 41.61,195.28 43.75,193.75 45.28,191.61 46.19,188.86"/>
    </edge>

    <edge id="b100_b150" from="b100" to="b150" priority="2">
        <lane id="b100_b150_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="114.50,-4.50 135.50,-4.50"/>
        <lane id="b100_b150_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="114.50,-1.75 135.50,-1.75"/>
    </edge>
    <edge id="b100_b50" from="b100" to="b50" priority="2">
        <lane id="b100_b50_0" index="0" allow="pedestrian" speed="8.33" length="33.50" width="2.00" shape="85.50,4.50 52.00,4.50"/>
        <lane id="b100_b50_1" index="1" disallow="pedestrian" speed="8.33" length="33.50" width="3.50" shape="85.50,1.75 52.00,1.75"/>
    </edge>
    <edge id="b100_c70" from="b100" to="c70" priority="2">
        <lane id="b100_c70_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="104.50,14.50 104.50,55.50"/>
        <lane id="b100_c70_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="101.75,14.50 101.75,55.50"/>
    </edge>
    <edge id="b150_b100" from="b150" to="b100" priority="2">
        <lane id="b150_b100_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="135.50,4.50 114.50,4.50"/>
        <lane id="b150_b100_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="135.50,1.75 114.50,1.75"/>
    </edge>
    <edge id="b150_m150" from="b150" to="m150" priority="1">
        <lane id="b150_m150_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="154.50,14.50 154.50,115.50"/>
        <lane id="b150_m150_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="151.75,14.50 151.75,115.50"/>
    </edge>
    <edge id="b150_se" from="b150" to="se.b150" priority="2">
        <lane id="b150_se_0" index="0" allow="pedestrian" speed="8.33" length="21.23" width="2.00" shape="164.50,-4.50 185.73,-4.50"/>
        <lane id="b150_se_1" index="1" disallow="pedestrian" speed="8.33" length="21.23" width="3.50" shape="164.50,-1.75 185.73,-1.75"/>
    </edge>
    <edge id="b50_b100" from="b50" to="b100" priority="2">
        <lane id="b50_b100_0" index="0" allow="pedestrian" speed="8.33" length="33.50" width="2.00" shape="52.00,-4.50 85.50,-4.50"/>
        <lane id="b50_b100_1" index="1" disallow="pedestrian" speed="8.33" length="33.50" width="3.50" shape="52.00,-1.75 85.50,-1.75"/>
    </edge>
    <edge id="b50_sw" from="b50" to="sw.b50" priority="2">
        <lane id="b50_sw_0" index="0" allow="pedestrian" speed="8.33" length="33.73" width="2.00" shape="48.00,4.50 14.27,4.50"/>
        <lane id="b50_sw_1" index="1" disallow="pedestrian" speed="8.33" length="33.73" width="3.50" shape="48.00,1.75 14.27,1.75"/>
    </edge>
    <edge id="c130_c70" from="c130" to="c70" priority="2">
        <lane id="c130_c70_0" index="0" allow="pedestrian" speed="8.33" length="31.00" width="2.00" shape="95.50,115.50 95.50,84.50"/>
        <lane id="c130_c70_1" index="1" disallow="pedestrian" speed="8.33" length="31.00" width="3.50" shape="98.25,115.50 98.25,84.50"/>
    </edge>
    <edge id="c130_m150" from="c130" to="m150" priority="1">
        <lane id="c130_m150_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="114.50,125.50 135.50,125.50"/>
        <lane id="c130_m150_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="114.50,128.25 135.50,128.25"/>
    </edge>
    <edge id="c130_t100" from="c130" to="t100" priority="2">
        <lane id="c130_t100_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="104.50,144.50 104.50,185.50"/>
        <lane id="c130_t100_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="101.75,144.50 101.75,185.50"/>
    </edge>
    <edge id="c70_b100" from="c70" to="b100" priority="2">
        <lane id="c70_b100_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="95.50,55.50 95.50,14.50"/>
        <lane id="c70_b100_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="98.25,55.50 98.25,14.50"/>
    </edge>
    <edge id="c70_c130" from="c70" to="c130" priority="2">
        <lane id="c70_c130_0" index="0" allow="pedestrian" speed="8.33" length="31.00" width="2.00" shape="104.50,84.50 104.50,115.50"/>
        <lane id="c70_c130_1" index="1" disallow="pedestrian" speed="8.33" length="31.00" width="3.50" shape="101.75,84.50 101.75,115.50"/>
    </edge>
    <edge id="c70_m50" from="c70" to="m50" priority="1">
        <lane id="c70_m50_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="85.50,74.50 64.50,74.50"/>
        <lane id="c70_m50_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="85.50,71.75 64.50,71.75"/>
    </edge>
    <edge id="l70_m50" from="l70" to="m50" priority="1">
        <lane id="l70_m50_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="14.50,65.50 35.50,65.50"/>
        <lane id="l70_m50_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="14.50,68.25 35.50,68.25"/>
    </edge>
    <edge id="l70_nw" from="l70" to="nw.l70" priority="2">
        <lane id="l70_nw_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="4.50,84.50 4.50,185.73"/>
        <lane id="l70_nw_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="1.75,84.50 1.75,185.73"/>
    </edge>
    <edge id="l70_sw" from="l70" to="sw.l70" priority="2">
        <lane id="l70_sw_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="-4.50,55.50 -4.50,14.27"/>
        <lane id="l70_sw_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="-1.75,55.50 -1.75,14.27"/>
    </edge>
    <edge id="m150_b150" from="m150" to="b150" priority="1">
        <lane id="m150_b150_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="145.50,115.50 145.50,14.50"/>
        <lane id="m150_b150_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="148.25,115.50 148.25,14.50"/>
    </edge>
    <edge id="m150_c130" from="m150" to="c130" priority="1">
        <lane id="m150_c130_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="135.50,134.50 114.50,134.50"/>
        <lane id="m150_c130_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="135.50,131.75 114.50,131.75"/>
    </edge>
    <edge id="m150_r130" from="m150" to="r130" priority="1">
        <lane id="m150_r130_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="164.50,125.50 185.50,125.50"/>
        <lane id="m150_r130_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="164.50,128.25 185.50,128.25"/>
    </edge>
    <edge id="m50_c70" from="m50" to="c70" priority="1">
        <lane id="m50_c70_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="64.50,65.50 85.50,65.50"/>
        <lane id="m50_c70_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="64.50,68.25 85.50,68.25"/>
    </edge>
    <edge id="m50_l70" from="m50" to="l70" priority="1">
        <lane id="m50_l70_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="35.50,74.50 14.50,74.50"/>
        <lane id="m50_l70_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="35.50,71.75 14.50,71.75"/>
    </edge>
    <edge id="m50_t50" from="m50" to="t50" priority="1">
        <lane id="m50_t50_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="54.50,84.50 54.50,185.50"/>
        <lane id="m50_t50_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="51.75,84.50 51.75,185.50"/>
    </edge>
    <edge id="ne.r130.t150" from="ne.r130" to="ne.t150" priority="2" shape="200.00,186.00 199.73,188.73 198.93,191.36 197.64,193.78 195.90,195.90 193.78,197.64 191.36,198.93 188.73,199.73 186.00,200.00">
        <lane id="ne.r130.t150_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="204.45,186.71 204.16,189.61 203.11,193.09 201.40,196.29 199.10,199.10 196.29,201.40 193.09,203.11 189.61,204.16 186.71,204.45"/>
        <lane id="ne.r130.t150_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="201.71,186.44 201.45,189.07 200.55,192.03 199.10,194.76 197.14,197.14 194.76,199.10 192.03,200.55 189.07,201.45 186.44,201.71"/>
    </edge>
    <edge id="ne.t150.r130" from="ne.t150" to="ne.r130" priority="2" shape="186.00,200.00 188.73,199.73 191.36,198.93 193.78,197.64 195.90,195.90 197.64,193.78 198.93,191.36 199.73,188.73 200.00,186.00">
        <lane id="ne.t150.r130_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="185.83,195.50 187.85,195.30 189.63,194.75 191.27,193.88 192.70,192.70 193.88,191.27 194.75,189.63 195.30,187.85 195.50,185.83"/>
        <lane id="ne.t150.r130_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="186.10,198.23 188.39,198.01 190.69,197.31 192.80,196.18 194.66,194.66 196.18,192.80 197.31,190.69 198.01,188.39 198.23,186.10"/>
    </edge>
    <edge id="ne_r130" from="ne.r130" to="r130" priority="2">
        <lane id="ne_r130_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="195.50,185.73 195.50,144.50"/>
        <lane id="ne_r130_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="198.25,185.73 198.25,144.50"/>
    </edge>
    <edge id="ne_t150" from="ne.t150" to="t150" priority="2">
        <lane id="ne_t150_0" index="0" allow="pedestrian" speed="8.33" length="33.73" width="2.00" shape="185.73,204.50 152.00,204.50"/>
        <lane id="ne_t150_1" index="1" disallow="pedestrian" speed="8.33" length="33.73" width="3.50" shape="185.73,201.75 152.00,201.75"/>
    </edge>
    <edge id="nw.l70.t50" from="nw.l70" to="nw.t50" priority="2" shape="0.00,186.00 0.27,188.73 1.07,191.36 2.36,193.78 4.10,195.90 6.22,197.64 8.64,198.93 11.27,199.73 14.00,200.00">
        <lane id="nw.l70.t50_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="4.50,185.83 4.70,187.85 5.25,189.63 6.12,191.27 7.30,192.70 8.73,193.88 10.37,194.75 12.15,195.30 14.17,195.50"/>
        <lane id="nw.l70.t50_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="1.77,186.10 1.99,188.39 2.69,190.69 3.82,192.80 5.34,194.66 7.20,196.18 9.31,197.31 11.61,198.01 13.90,198.23"/>
    </edge>
    <edge id="nw.t50.l70" from="nw.t50" to="nw.l70" priority="2" shape="14.00,200.00 11.27,199.73 8.64,198.93 6.22,197.64 4.10,195.90 2.36,193.78 1.07,191.36 0.27,188.73 0.00,186.00">
        <lane id="nw.t50.l70_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="13.29,204.45 10.39,204.16 6.91,203.11 3.71,201.40 0.90,199.10 -1.40,196.29 -3.11,193.09 -4.16,189.61 -4.45,186.71"/>
        <lane id="nw.t50.l70_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="13.56,201.71 10.93,201.45 7.97,200.55 5.24,199.10 2.86,197.14 0.90,194.76 -0.55,192.03 -1.45,189.07 -1.71,186.44"/>
    </edge>
    <edge id="nw_l70" from="nw.l70" to="l70" priority="2">
        <lane id="nw_l70_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="-4.50,185.73 -4.50,84.50"/>
        <lane id="nw_l70_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="-1.75,185.73 -1.75,84.50"/>
    </edge>
    <edge id="nw_t50" from="nw.t50" to="t50" priority="2">
        <lane id="nw_t50_0" index="0" allow="pedestrian" speed="8.33" length="21.23" width="2.00" shape="14.27,195.50 35.50,195.50"/>
        <lane id="nw_t50_1" index="1" disallow="pedestrian" speed="8.33" length="21.23" width="3.50" shape="14.27,198.25 35.50,198.25"/>
    </edge>
    <edge id="r130_m150" from="r130" to="m150" priority="1">
        <lane id="r130_m150_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="185.50,134.50 164.50,134.50"/>
        <lane id="r130_m150_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="185.50,131.75 164.50,131.75"/>
    </edge>
    <edge id="r130_ne" from="r130" to="ne.r130" priority="2">
        <lane id="r130_ne_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="204.50,144.50 204.50,185.73"/>
        <lane id="r130_ne_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="201.75,144.50 201.75,185.73"/>
    </edge>
    <edge id="r130_se" from="r130" to="se.r130" priority="2">
        <lane id="r130_se_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="195.50,115.50 195.50,14.27"/>
        <lane id="r130_se_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="198.25,115.50 198.25,14.27"/>
    </edge>
    <edge id="se.b150.r130" from="se.b150" to="se.r130" priority="2" shape="186.00,0.00 188.73,0.27 191.36,1.07 193.78,2.36 195.90,4.10 197.64,6.22 198.93,8.64 199.73,11.27 200.00,14.00">
        <lane id="se.b150.r130_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="186.71,-4.45 189.61,-4.16 193.09,-3.11 196.29,-1.40 199.10,0.90 201.40,3.71 203.11,6.91 204.16,10.39 204.45,13.29"/>
        <lane id="se.b150.r130_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="186.44,-1.71 189.07,-1.45 192.03,-0.55 194.76,0.90 197.14,2.86 199.10,5.24 200.55,7.97 201.45,10.93 201.71,13.56"/>
    </edge>
    <edge id="se.r130.b150" from="se.r130" to="se.b150" priority="2" shape="200.00,14.00 199.73,11.27 198.93,8.64 197.64,6.22 195.90,4.10 193.78,2.36 191.36,1.07 188.73,0.27 186.00,0.00">
        <lane id="se.r130.b150_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="195.50,14.17 195.30,12.15 194.75,10.37 193.88,8.73 192.70,7.30 191.27,6.12 189.63,5.25 187.85,4.70 185.83,4.50"/>
        <lane id="se.r130.b150_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="198.23,13.90 198.01,11.61 197.31,9.31 196.18,7.20 194.66,5.34 192.80,3.82 190.69,2.69 188.39,1.99 186.10,1.77"/>
    </edge>
    <edge id="se_b150" from="se.b150" to="b150" priority="2">
        <lane id="se_b150_0" index="0" allow="pedestrian" speed="8.33" length="21.23" width="2.00" shape="185.73,4.50 164.50,4.50"/>
        <lane id="se_b150_1" index="1" disallow="pedestrian" speed="8.33" length="21.23" width="3.50" shape="185.73,1.75 164.50,1.75"/>
    </edge>
    <edge id="se_r130" from="se.r130" to="r130" priority="2">
        <lane id="se_r130_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="204.50,14.27 204.50,115.50"/>
        <lane id="se_r130_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="201.75,14.27 201.75,115.50"/>
    </edge>
    <edge id="sw.b50.l70" from="sw.b50" to="sw.l70" priority="2" shape="14.00,0.00 11.27,0.27 8.64,1.07 6.22,2.36 4.10,4.10 2.36,6.22 1.07,8.64 0.27,11.27 0.00,14.00">
        <lane id="sw.b50.l70_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="14.17,4.50 12.15,4.70 10.37,5.25 8.73,6.12 7.30,7.30 6.12,8.73 5.25,10.37 4.70,12.15 4.50,14.17"/>
        <lane id="sw.b50.l70_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="13.90,1.77 11.61,1.99 9.31,2.69 7.20,3.82 5.34,5.34 3.82,7.20 2.69,9.31 1.99,11.61 1.77,13.90"/>
    </edge>
    <edge id="sw.l70.b50" from="sw.l70" to="sw.b50" priority="2" shape="0.00,14.00 0.27,11.27 1.07,8.64 2.36,6.22 4.10,4.10 6.22,2.36 8.64,1.07 11.27,0.27 14.00,0.00">
        <lane id="sw.l70.b50_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="-4.45,13.29 -4.16,10.39 -3.11,6.91 -1.40,3.71 0.90,0.90 3.71,-1.40 6.91,-3.11 10.39,-4.16 13.29,-4.45"/>
        <lane id="sw.l70.b50_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="-1.71,13.56 -1.45,10.93 -0.55,7.97 0.90,5.24 2.86,2.86 5.24,0.90 7.97,-0.55 10.93,-1.45 13.56,-1.71"/>
    </edge>
    <edge id="sw_b50" from="sw.b50" to="b50" priority="2">
        <lane id="sw_b50_0" index="0" allow="pedestrian" speed="8.33" length="33.73" width="2.00" shape="14.27,-4.50 48.00,-4.50"/>
        <lane id="sw_b50_1" index="1" disallow="pedestrian" speed="8.33" length="33.73" width="3.50" shape="14.27,-1.75 48.00,-1.75"/>
    </edge>
    <edge id="sw_l70" from="sw.l70" to="l70" priority="2">
        <lane id="sw_l70_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="4.50,14.27 4.50,55.50"/>
        <lane id="sw_l70_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="1.75,14.27 1.75,55.50"/>
    </edge>
    <edge id="t100_c130" from="t100" to="c130" priority="2">
        <lane id="t100_c130_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="95.50,185.50 95.50,144.50"/>
        <lane id="t100_c130_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="98.25,185.50 98.25,144.50"/>
    </edge>
    <edge id="t100_t150" from="t100" to="t150" priority="2">
        <lane id="t100_t150_0" index="0" allow="pedestrian" speed="8.33" length="33.50" width="2.00" shape="114.50,195.50 148.00,195.50"/>
        <lane id="t100_t150_1" index="1" disallow="pedestrian" speed="8.33" length="33.50" width="3.50" shape="114.50,198.25 148.00,198.25"/>
    </edge>
    <edge id="t100_t50" from="t100" to="t50" priority="2">
        <lane id="t100_t50_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="85.50,204.50 64.50,204.50"/>
        <lane id="t100_t50_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="85.50,201.75 64.50,201.75"/>
    </edge>
    <edge id="t150_ne" from="t150" to="ne.t150" priority="2">
        <lane id="t150_ne_0" index="0" allow="pedestrian" speed="8.33" length="33.73" width="2.00" shape="152.00,195.50 185.73,195.50"/>
        <lane id="t150_ne_1" index="1" disallow="pedestrian" speed="8.33" length="33.73" width="3.50" shape="152.00,198.25 185.73,198.25"/>
    </edge>
    <edge id="t150_t100" from="t150" to="t100" priority="2">
        <lane id="t150_t100_0" index="0" allow="pedestrian" speed="8.33" length="33.50" width="2.00" shape="148.00,204.50 114.50,204.50"/>
        <lane id="t150_t100_1" index="1" disallow="pedestrian" speed="8.33" length="33.50" width="3.50" shape="148.00,201.75 114.50,201.75"/>
    </edge>
    <edge id="t50_m50" from="t50" to="m50" priority="1">
        <lane id="t50_m50_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="45.50,185.50 45.50,84.50"/>
        <lane id="t50_m50_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="48.25,185.50 48.25,84.50"/>
    </edge>
    <edge id="t50_nw" from="t50" to="nw.t50" priority="2">
        <lane id="t50_nw_0" index="0" allow="pedestrian" speed="8.33" length="21.23" width="2.00" shape="35.50,204.50 14.27,204.50"/>
        <lane id="t50_nw_1" index="1" disallow="pedestrian" speed="8.33" length="21.23" width="3.50" shape="35.50,201.75 14.27,201.75"/>
    </edge>
    <edge id="t50_t100" from="t50" to="t100" priority="2">
        <lane id="t50_t100_0" index="0" allow="pedestrian" speed="8.33" length="21.00" width="2.00" shape="64.50,195.50 85.50,195.50"/>
        <lane id="t50_t100_1" index="1" disallow="pedestrian" speed="8.33" length="21.00" width="3.50" shape="64.50,198.25 85.50,198.25"/>
    </edge>

    <tlLogic id="b100" type="static" programID="0" offset="0">
        <phase duration="36" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="b150" type="static" programID="0" offset="0">
        <phase duration="36" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c130" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c70" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="l70" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="r130" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="t100" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="t50" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>

    <junction id="b100" type="traffic_light" x="100.00" y="0.00" incLanes="c70_b100_0 c70_b100_1 b150_b100_0 b150_b100_1 b50_b100_0 b50_b100_1 :b100_w1_0 :b100_w2_0 :b100_w0_0" intLanes=":b100_6_0 :b100_7_0 :b100_8_0 :b100_3_0 :b100_4_0 :b100_9_0 :b100_c0_0 :b100_c1_0 :b100_c2_0" shape="94.50,14.50 105.50,14.50 105.75,11.75 106.50,9.50 107.75,7.75 109.50,6.50 111.75,5.75 114.50,5.50 114.50,-5.50 85.50,-5.50 85.50,5.50 88.25,5.75 90.50,6.50 92.25,7.75 93.50,9.50 94.25,11.75" radius="9.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="b150" type="traffic_light" x="150.00" y="0.00" incLanes="m150_b150_0 m150_b150_1 se_b150_0 se_b150_1 b100_b150_0 b100_b150_1 :b150_w1_0 :b150_w2_0 :b150_w0_0" intLanes=":b150_6_0 :b150_7_0 :b150_8_0 :b150_3_0 :b150_4_0 :b150_9_0 :b150_c0_0 :b150_c1_0 :b150_c2_0" shape="144.50,14.50 155.50,14.50 155.75,11.75 156.50,9.50 157.75,7.75 159.50,6.50 161.75,5.75 164.50,5.50 164.50,-5.50 135.50,-5.50 135.50,5.50 138.25,5.75 140.50,6.50 142.25,7.75 143.50,9.50 144.25,11.75" radius="9.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="b50" type="priority" x="50.00" y="0.00" incLanes="b100_b50_0 b100_b50_1 sw_b50_0 sw_b50_1 :b50_w1_0" intLanes=":b50_0_0 :b50_1_0 :b50_c0_0" shape="52.00,5.50 52.00,-5.50 48.00,-5.50 48.00,5.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c130" type="traffic_light" x="100.00" y="130.00" incLanes="t100_c130_0 t100_c130_1 m150_c130_0 m150_c130_1 c70_c130_0 c70_c130_1 :c130_w1_0 :c130_w2_0 :c130_w0_0" intLanes=":c130_0_0 :c130_6_0 :c130_7_0 :c130_8_0 :c130_9_0 :c130_5_0 :c130_c0_0 :c130_c1_0 :c130_c2_0" shape="94.50,144.50 105.50,144.50 105.75,141.75 106.50,139.50 107.75,137.75 109.50,136.50 111.75,135.75 114.50,135.50 114.50,124.50 111.75,124.25 109.50,123.50 107.75,122.25 106.50,120.50 105.75,118.25 105.50,115.50 94.50,115.50" radius="9.00">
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
    <junction id="c70" type="traffic_light" x="100.00" y="70.00" incLanes="c130_c70_0 c130_c70_1 b100_c70_0 b100_c70_1 m50_c70_0 m50_c70_1 :c70_w1_0 :c70_w2_0 :c70_w0_0" intLanes=":c70_6_0 :c70_1_0 :c70_2_0 :c70_7_0 :c70_8_0 :c70_9_0 :c70_c0_0 :c70_c1_0 :c70_c2_0" shape="94.50,84.50 105.50,84.50 105.50,55.50 94.50,55.50 94.25,58.25 93.50,60.50 92.25,62.25 90.50,63.50 88.25,64.25 85.50,64.50 85.50,75.50 88.25,75.75 90.50,76.50 92.25,77.75 93.50,79.50 94.25,81.75" radius="9.00">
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
    <junction id="l70" type="traffic_light" x="0.00" y="70.00" incLanes="nw_l70_0 nw_l70_1 m50_l70_0 m50_l70_1 sw_l70_0 sw_l70_1 :l70_w1_0 :l70_w2_0 :l70_w0_0" intLanes=":l70_0_0 :l70_6_0 :l70_7_0 :l70_8_0 :l70_9_0 :l70_5_0 :l70_c0_0 :l70_c1_0 :l70_c2_0" shape="-5.50,84.50 5.50,84.50 5.75,81.75 6.50,79.50 7.75,77.75 9.50,76.50 11.75,75.75 14.50,75.50 14.50,64.50 11.75,64.25 9.50,63.50 7.75,62.25 6.50,60.50 5.75,58.25 5.50,55.50 -5.50,55.50" radius="9.00">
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
    <junction id="m150" type="priority" x="150.00" y="130.00" incLanes="r130_m150_0 r130_m150_1 b150_m150_0 b150_m150_1 c130_m150_0 c130_m150_1 :m150_w1_0 :m150_w2_0 :m150_w0_0" intLanes=":m150_0_0 :m150_6_0 :m150_2_0 :m150_3_0 :m150_7_0 :m150_5_0 :m150_c0_0 :m150_c1_0 :m150_c2_0" shape="164.50,135.50 164.50,124.50 161.75,124.25 159.50,123.50 157.75,122.25 156.50,120.50 155.75,118.25 155.50,115.50 144.50,115.50 144.25,118.25 143.50,120.50 142.25,122.25 140.50,123.50 138.25,124.25 135.50,124.50 135.50,135.50" radius="9.00">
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
    <junction id="m50" type="priority" x="50.00" y="70.00" incLanes="t50_m50_0 t50_m50_1 c70_m50_0 c70_m50_1 l70_m50_0 l70_m50_1 :m50_w1_0 :m50_w2_0 :m50_w0_0" intLanes=":m50_0_0 :m50_1_0 :m50_6_0 :m50_3_0 :m50_4_0 :m50_7_0 :m50_c0_0 :m50_c1_0 :m50_c2_0" shape="44.50,84.50 55.50,84.50 55.75,81.75 56.50,79.50 57.75,77.75 59.50,76.50 61.75,75.75 64.50,75.50 64.50,64.50 35.50,64.50 35.50,75.50 38.25,75.75 40.50,76.50 42.25,77.75 43.50,79.50 44.25,81.75" radius="9.00">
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
    <junction id="ne.r130" type="priority" x="200.00" y="186.00" incLanes="r130_ne_0 r130_ne_1 ne.t150.r130_0 ne.t150.r130_1 :ne.r130_w1_0" intLanes=":ne.r130_0_0 :ne.r130_1_0 :ne.r130_c0_0" shape="205.50,185.73 194.50,185.73 205.45,186.81 205.48,186.41 205.49,186.27 205.50,186.13" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="ne.t150" type="priority" x="186.00" y="200.00" incLanes="ne.r130.t150_0 ne.r130.t150_1 t150_ne_0 t150_ne_1 :ne.t150_w1_0" intLanes=":ne.t150_0_0 :ne.t150_1_0 :ne.t150_c0_0" shape="186.81,205.45 185.73,194.50 185.73,205.50 186.13,205.50 186.27,205.49 186.41,205.48" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="nw.l70" type="priority" x="0.00" y="186.00" incLanes="nw.t50.l70_0 nw.t50.l70_1 l70_nw_0 l70_nw_1 :nw.l70_w1_0" intLanes=":nw.l70_0_0 :nw.l70_1_0 :nw.l70_c0_0" shape="-5.45,186.81 5.50,185.73 -5.50,185.73 -5.50,186.13 -5.49,186.27 -5.48,186.41" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="nw.t50" type="priority" x="14.00" y="200.00" incLanes="t50_nw_0 t50_nw_1 nw.l70.t50_0 nw.l70.t50_1 :nw.t50_w1_0" intLanes=":nw.t50_0_0 :nw.t50_1_0 :nw.t50_c0_0" shape="14.27,205.50 14.27,194.50 13.19,205.45 13.59,205.48 13.73,205.49 13.87,205.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="r130" type="traffic_light" x="200.00" y="130.00" incLanes="ne_r130_0 ne_r130_1 se_r130_0 se_r130_1 m150_r130_0 m150_r130_1 :r130_w1_0 :r130_w2_0 :r130_w0_0" intLanes=":r130_6_0 :r130_1_0 :r130_2_0 :r130_7_0 :r130_8_0 :r130_9_0 :r130_c0_0 :r130_c1_0 :r130_c2_0" shape="194.50,144.50 205.50,144.50 205.50,115.50 194.50,115.50 194.25,118.25 193.50,120.50 192.25,122.25 190.50,123.50 188.25,124.25 185.50,124.50 185.50,135.50 188.25,135.75 190.50,136.50 192.25,137.75 193.50,139.50 194.25,141.75" radius="9.00">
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
    <junction id="se.b150" type="priority" x="186.00" y="0.00" incLanes="se.r130.b150_0 se.r130.b150_1 b150_se_0 b150_se_1 :se.b150_w1_0" intLanes=":se.b150_0_0 :se.b150_1_0 :se.b150_c0_0" shape="185.73,5.50 186.81,-5.45 186.41,-5.48 186.27,-5.49 186.13,-5.50 185.73,-5.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="se.r130" type="priority" x="200.00" y="14.00" incLanes="r130_se_0 r130_se_1 se.b150.r130_0 se.b150.r130_1 :se.r130_w1_0" intLanes=":se.r130_0_0 :se.r130_1_0 :se.r130_c0_0" shape="194.50,14.27 205.50,14.27 205.50,13.87 205.49,13.73 205.48,13.59 205.45,13.19" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="sw.b50" type="priority" x="14.00" y="0.00" incLanes="b50_sw_0 b50_sw_1 sw.l70.b50_0 sw.l70.b50_1 :sw.b50_w1_0" intLanes=":sw.b50_0_0 :sw.b50_1_0 :sw.b50_c0_0" shape="14.27,5.50 14.27,-5.50 13.87,-5.50 13.73,-5.49 13.59,-5.48 13.19,-5.45" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="sw.l70" type="priority" x="0.00" y="14.00" incLanes="l70_sw_0 l70_sw_1 sw.b50.l70_0 sw.b50.l70_1 :sw.l70_w1_0" intLanes=":sw.l70_0_0 :sw.l70_1_0 :sw.l70_c0_0" shape="-5.50,14.27 5.50,14.27 -5.45,13.19 -5.48,13.59 -5.49,13.73 -5.50,13.87" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="t100" type="traffic_light" x="100.00" y="200.00" incLanes="t150_t100_0 t150_t100_1 c130_t100_0 c130_t100_1 t50_t100_0 t50_t100_1 :t100_w1_0 :t100_w2_0 :t100_w0_0" intLanes=":t100_0_0 :t100_6_0 :t100_7_0 :t100_8_0 :t100_9_0 :t100_5_0 :t100_c0_0 :t100_c1_0 :t100_c2_0" shape="114.50,205.50 114.50,194.50 111.75,194.25 109.50,193.50 107.75,192.25 106.50,190.50 105.75,188.25 105.50,185.50 94.50,185.50 94.25,188.25 93.50,190.50 92.25,192.25 90.50,193.50 88.25,194.25 85.50,194.50 85.50,205.50" radius="9.00">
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
    <junction id="t150" type="priority" x="150.00" y="200.00" incLanes="ne_t150_0 ne_t150_1 t100_t150_0 t100_t150_1 :t150_w1_0" intLanes=":t150_0_0 :t150_1_0 :t150_c0_0" shape="152.00,205.50 152.00,194.50 148.00,194.50 148.00,205.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="t50" type="traffic_light" x="50.00" y="200.00" incLanes="t100_t50_0 t100_t50_1 m50_t50_0 m50_t50_1 nw_t50_0 nw_t50_1 :t50_w1_0 :t50_w2_0 :t50_w0_0" intLanes=":t50_0_0 :t50_6_0 :t50_7_0 :t50_8_0 :t50_9_0 :t50_5_0 :t50_c0_0 :t50_c1_0 :t50_c2_0" shape="64.50,205.50 64.50,194.50 61.75,194.25 59.50,193.50 57.75,192.25 56.50,190.50 55.75,188.25 55.50,185.50 44.50,185.50 44.25,188.25 43.50,190.50 42.25,192.25 40.50,193.50 38.25,194.25 35.50,194.50 35.50,205.50" radius="9.00">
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

    <junction id=":b100_6_0" type="internal" x="89.50" y="2.32" incLanes=":b100_0_0" intLanes=":b100_3_0 :b100_c0_0 :b100_c2_0"/>
    <junction id=":b100_7_0" type="internal" x="110.50" y="-1.18" incLanes=":b100_1_0" intLanes=":b100_3_0 :b100_4_0 :b100_5_0 :b100_c0_0 :b100_c1_0"/>
    <junction id=":b100_8_0" type="internal" x="102.32" y="10.50" incLanes=":b100_2_0" intLanes=":b100_5_0 :b100_c0_0 :b100_c1_0"/>
    <junction id=":b100_9_0" type="internal" x="91.51" y="-0.89" incLanes=":b100_5_0 b150_b100_1" intLanes=":b100_1_0 :b100_2_0 :b100_3_0 :b100_c0_0 :b100_c2_0"/>
    <junction id=":b150_6_0" type="internal" x="139.50" y="2.32" incLanes=":b150_0_0" intLanes=":b150_3_0 :b150_c0_0 :b150_c2_0"/>
    <junction id=":b150_7_0" type="internal" x="160.50" y="-1.18" incLanes=":b150_1_0" intLanes=":b150_3_0 :b150_4_0 :b150_5_0 :b150_c0_0 :b150_c1_0"/>
    <junction id=":b150_8_0" type="internal" x="152.32" y="10.50" incLanes=":b150_2_0" intLanes=":b150_5_0 :b150_c0_0 :b150_c1_0"/>
    <junction id=":b150_9_0" type="internal" x="141.51" y="-0.89" incLanes=":b150_5_0 se_b150_1" intLanes=":b150_1_0 :b150_2_0 :b150_3_0 :b150_c0_0 :b150_c2_0"/>
    <junction id=":c130_6_0" type="internal" x="99.11" y="138.49" incLanes=":c130_1_0 c70_c130_1" intLanes=":c130_3_0 :c130_4_0 :c130_5_0 :c130_c0_0 :c130_c1_0"/>
    <junction id=":c130_7_0" type="internal" x="102.32" y="140.50" incLanes=":c130_2_0" intLanes=":c130_5_0 :c130_c0_0 :c130_c1_0"/>
    <junction id=":c130_8_0" type="internal" x="98.82" y="119.50" incLanes=":c130_3_0" intLanes=":c130_0_0 :c130_1_0 :c130_5_0 :c130_c1_0 :c130_c2_0"/>
    <junction id=":c130_9_0" type="internal" x="110.50" y="127.68" incLanes=":c130_4_0" intLanes=":c130_1_0 :c130_c1_0 :c130_c2_0"/>
    <junction id=":c70_6_0" type="internal" x="89.50" y="72.32" incLanes=":c70_0_0" intLanes=":c70_3_0 :c70_c0_0 :c70_c2_0"/>
    <junction id=":c70_7_0" type="internal" x="100.89" y="61.51" incLanes=":c70_3_0 c130_c70_1" intLanes=":c70_0_0 :c70_1_0 :c70_5_0 :c70_c1_0 :c70_c2_0"/>
    <junction id=":c70_8_0" type="internal" x="97.68" y="59.50" incLanes=":c70_4_0" intLanes=":c70_1_0 :c70_c1_0 :c70_c2_0"/>
    <junction id=":c70_9_0" type="internal" x="101.18" y="80.50" incLanes=":c70_5_0" intLanes=":c70_1_0 :c70_2_0 :c70_3_0 :c70_c0_0 :c70_c2_0"/>
    <junction id=":l70_6_0" type="internal" x="-0.89" y="78.49" incLanes=":l70_1_0 sw_l70_1" intLanes=":l70_3_0 :l70_4_0 :l70_5_0 :l70_c0_0 :l70_c1_0"/>
    <junction id=":l70_7_0" type="internal" x="2.32" y="80.50" incLanes=":l70_2_0" intLanes=":l70_5_0 :l70_c0_0 :l70_c1_0"/>
    <junction id=":l70_8_0" type="internal" x="-1.18" y="59.50" incLanes=":l70_3_0" intLanes=":l70_0_0 :l70_1_0 :l70_5_0 :l70_c1_0 :l70_c2_0"/>
    <junction id=":l70_9_0" type="internal" x="10.50" y="67.68" incLanes=":l70_4_0" intLanes=":l70_1_0 :l70_c1_0 :l70_c2_0"/>
    <junction id=":m150_6_0" type="internal" x="158.49" y="130.89" incLanes=":m150_1_0 c130_m150_1" intLanes=":m150_3_0 :m150_4_0 :m150_5_0 :m150_c0_0 :m150_c1_0"/>
    <junction id=":m150_7_0" type="internal" x="147.68" y="119.50" incLanes=":m150_4_0" intLanes=":m150_1_0 :m150_c1_0 :m150_c2_0"/>
    <junction id=":m50_6_0" type="internal" x="52.32" y="80.50" incLanes=":m50_2_0" intLanes=":m50_5_0 :m50_c0_0 :m50_c1_0"/>
    <junction id=":m50_7_0" type="internal" x="41.51" y="69.11" incLanes=":m50_5_0 c70_m50_1" intLanes=":m50_1_0 :m50_2_0 :m50_3_0 :m50_c0_0 :m50_c2_0"/>
    <junction id=":r130_6_0" type="internal" x="189.50" y="132.32" incLanes=":r130_0_0" intLanes=":r130_3_0 :r130_c0_0 :r130_c2_0"/>
    <junction id=":r130_7_0" type="internal" x="200.89" y="121.51" incLanes=":r130_3_0 ne_r130_1" intLanes=":r130_0_0 :r130_1_0 :r130_5_0 :r130_c1_0 :r130_c2_0"/>
    <junction id=":r130_8_0" type="internal" x="197.68" y="119.50" incLanes=":r130_4_0" intLanes=":r130_1_0 :r130_c1_0 :r130_c2_0"/>
    <junction id=":r130_9_0" type="internal" x="201.18" y="140.50" incLanes=":r130_5_0" intLanes=":r130_1_0 :r130_2_0 :r130_3_0 :r130_c0_0 :r130_c2_0"/>
    <junction id=":t100_6_0" type="internal" x="108.49" y="200.89" incLanes=":t100_1_0 t50_t100_1" intLanes=":t100_3_0 :t100_4_0 :t100_5_0 :t100_c0_0 :t100_c1_0"/>
    <junction id=":t100_7_0" type="internal" x="110.50" y="197.68" incLanes=":t100_2_0" intLanes=":t100_5_0 :t100_c0_0 :t100_c1_0"/>
    <junction id=":t100_8_0" type="internal" x="89.50" y="201.18" incLanes=":t100_3_0" intLanes=":t100_0_0 :t100_1_0 :t100_5_0 :t100_c1_0 :t100_c2_0"/>
    <junction id=":t100_9_0" type="internal" x="97.68" y="189.50" incLanes=":t100_4_0" intLanes=":t100_1_0 :t100_c1_0 :t100_c2_0"/>
    <junction id=":t50_6_0" type="internal" x="58.49" y="200.89" incLanes=":t50_1_0 nw_t50_1" intLanes=":t50_3_0 :t50_4_0 :t50_5_0 :t50_c0_0 :t50_c1_0"/>
    <junction id=":t50_7_0" type="internal" x="60.50" y="197.68" incLanes=":t50_2_0" intLanes=":t50_5_0 :t50_c0_0 :t50_c1_0"/>
    <junction id=":t50_8_0" type="internal" x="39.50" y="201.18" incLanes=":t50_3_0" intLanes=":t50_0_0 :t50_1_0 :t50_5_0 :t50_c1_0 :t50_c2_0"/>
    <junction id=":t50_9_0" type="internal" x="47.68" y="189.50" incLanes=":t50_4_0" intLanes=":t50_1_0 :t50_c1_0 :t50_c2_0"/>

    <connection from="b100_b150" to="b150_se" fromLane="1" toLane="1" via=":b150_4_0" tl="b150" linkIndex="4" dir="s" state="o"/>
    <connection from="b100_b150" to="b150_m150" fromLane="1" toLane="1" via=":b150_5_0" tl="b150" linkIndex="5" dir="l" state="o"/>
    <connection from="b100_b50" to="b50_sw" fromLane="1" toLane="1" via=":b50_0_0" dir="s" state="M"/>
    <connection from="b100_c70" to="c70_c130" fromLane="1" toLane="1" via=":c70_2_0" tl="c70" linkIndex="2" dir="s" state="o"/>
    <connection from="b100_c70" to="c70_m50" fromLane="1" toLane="1" via=":c70_3_0" tl="c70" linkIndex="3" dir="l" state="o"/>
    <connection from="b150_b100" to="b100_c70" fromLane="1" toLane="1" via=":b100_2_0" tl="b100" linkIndex="2" dir="r" state="o"/>
    <connection from="b150_b100" to="b100_b50" fromLane="1" toLane="1" via=":b100_3_0" tl="b100" linkIndex="3" dir="s" state="o"/>
    <connection from="b150_m150" to="m150_r130" fromLane="1" toLane="1" via=":m150_2_0" dir="r" state="m"/>
    <connection from="b150_m150" to="m150_c130" fromLane="1" toLane="1" via=":m150_3_0" dir="l" state="m"/>
    <connection from="b150_se" to="se.b150.r130" fromLane="1" toLane="1" via=":se.b150_1_0" dir="s" state="M"/>
    <connection from="b50_b100" to="b100_b150" fromLane="1" toLane="1" via=":b100_4_0" tl="b100" linkIndex="4" dir="s" state="o"/>
    <connection from="b50_b100" to="b100_c70" fromLane="1" toLane="1" via=":b100_5_0" tl="b100" linkIndex="5" dir="l" state="o"/>
    <connection from="b50_sw" to="sw.b50.l70" fromLane="1" toLane="1" via=":sw.b50_0_0" dir="s" state="M"/>
    <connection from="c130_c70" to="c70_m50" fromLane="1" toLane="1" via=":c70_0_0" tl="c70" linkIndex="0" dir="r" state="o"/>
    <connection from="c130_c70" to="c70_b100" fromLane="1" toLane="1" via=":c70_1_0" tl="c70" linkIndex="1" dir="s" state="o"/>
    <connection from="c130_m150" to="m150_b150" fromLane="1" toLane="1" via=":m150_4_0" dir="r" state="m"/>
    <connection from="c130_m150" to="m150_r130" fromLane="1" toLane="1" via=":m150_5_0" dir="s" state="M"/>
    <connection from="c130_t100" to="t100_t150" fromLane="1" toLane="1" via=":t100_2_0" tl="t100" linkIndex="2" dir="r" state="o"/>
    <connection from="c130_t100" to="t100_t50" fromLane="1" toLane="1" via=":t100_3_0" tl="t100" linkIndex="3" dir="l" state="o"/>
    <connection from="c70_b100" to="b100_b50" fromLane="1" toLane="1" via=":b100_0_0" tl="b100" linkIndex="0" dir="r" state="o"/>
    <connection from="c70_b100" to="b100_b150" fromLane="1" toLane="1" via=":b100_1_0" tl="b100" linkIndex="1" dir="l" state="o"/>
    <connection from="c70_c130" to="c130_m150" fromLane="1" toLane="1" via=":c130_4_0" tl="c130" linkIndex="4" dir="r" state="o"/>
    <connection from="c70_c130" to="c130_t100" fromLane="1" toLane="1" via=":c130_5_0" tl="c130" linkIndex="5" dir="s" state="o"/>
    <connection from="c70_m50" to="m50_t50" fromLane="1" toLane="1" via=":m50_2_0" dir="r" state="m"/>
    <connection from="c70_m50" to="m50_l70" fromLane="1" toLane="1" via=":m50_3_0" dir="s" state="M"/>
    <connection from="l70_m50" to="m50_c70" fromLane="1" toLane="1" via=":m50_4_0" dir="s" state="M"/>
    <connection from="l70_m50" to="m50_t50" fromLane="1" toLane="1" via=":m50_5_0" dir="l" state="m"/>
    <connection from="l70_nw" to="nw.l70.t50" fromLane="1" toLane="1" via=":nw.l70_1_0" dir="s" state="M"/>
    <connection from="l70_sw" to="sw.l70.b50" fromLane="1" toLane="1" via=":sw.l70_0_0" dir="s" state="M"/>
    <connection from="m150_b150" to="b150_b100" fromLane="1" toLane="1" via=":b150_0_0" tl="b150" linkIndex="0" dir="r" state="o"/>
    <connection from="m150_b150" to="b150_se" fromLane="1" toLane="1" via=":b150_1_0" tl="b150" linkIndex="1" dir="l" state="o"/>
    <connection from="m150_c130" to="c130_t100" fromLane="1" toLane="1" via=":c130_2_0" tl="c130" linkIndex="2" dir="r" state="o"/>
    <connection from="m150_c130" to="c130_c70" fromLane="1" toLane="1" via=":c130_3_0" tl="c130" linkIndex="3" dir="l" state="o"/>
    <connection from="m150_r130" to="r130_se" fromLane="1" toLane="1" via=":r130_4_0" tl="r130" linkIndex="4" dir="r" state="o"/>
    <connection from="m150_r130" to="r130_ne" fromLane="1" toLane="1" via=":r130_5_0" tl="r130" linkIndex="5" dir="l" state="o"/>
    <connection from="m50_c70" to="c70_b100" fromLane="1" toLane="1" via=":c70_4_0" tl="c70" linkIndex="4" dir="r" state="o"/>
    <connection from="m50_c70" to="c70_c130" fromLane="1" toLane="1" via=":c70_5_0" tl="c70" linkIndex="5" dir="l" state="o"/>
    <connection from="m50_l70" to="l70_nw" fromLane="1" toLane="1" via=":l70_2_0" tl="l70" linkIndex="2" dir="r" state="o"/>
    <connection from="m50_l70" to="l70_sw" fromLane="1" toLane="1" via=":l70_3_0" tl="l70" linkIndex="3" dir="l" state="o"/>
    <connection from="m50_t50" to="t50_t100" fromLane="1" toLane="1" via=":t50_2_0" tl="t50" linkIndex="2" dir="r" state="o"/>
    <connection from="m50_t50" to="t50_nw" fromLane="1" toLane="1" via=":t50_3_0" tl="t50" linkIndex="3" dir="l" state="o"/>
    <connection from="ne.r130.t150" to="ne_t150" fromLane="1" toLane="1" via=":ne.t150_0_0" dir="s" state="M"/>
    <connection from="ne.t150.r130" to="ne_r130" fromLane="1" toLane="1" via=":ne.r130_1_0" dir="s" state="M"/>
    <connection from="ne_r130" to="r130_m150" fromLane="1" toLane="1" via=":r130_0_0" tl="r130" linkIndex="0" dir="r" state="o"/>
    <connection from="ne_r130" to="r130_se" fromLane="1" toLane="1" via=":r130_1_0" tl="r130" linkIndex="1" dir="s" state="o"/>
    <connection from="ne_t150" to="t150_t100" fromLane="1" toLane="1" via=":t150_0_0" dir="s" state="M"/>
    <connection from="nw.l70.t50" to="nw_t50" fromLane="1" toLane="1" via=":nw.t50_1_0" dir="s" state="M"/>
    <connection from="nw.t50.l70" to="nw_l70" fromLane="1" toLane="1" via=":nw.l70_0_0" dir="s" state="M"/>
    <connection from="nw_l70" to="l70_sw" fromLane="1" toLane="1" via=":l70_0_0" tl="l70" linkIndex="0" dir="s" state="o"/>
    <connection from="nw_l70" to="l70_m50" fromLane="1" toLane="1" via=":l70_1_0" tl="l70" linkIndex="1" dir="l" state="o"/>
    <connection from="nw_t50" to="t50_m50" fromLane="1" toLane="1" via=":t50_4_0" tl="t50" linkIndex="4" dir="r" state="o"/>
    <connection from="nw_t50" to="t50_t100" fromLane="1" toLane="1" via=":t50_5_0" tl="t50" linkIndex="5" dir="s" state="o"/>
    <connection from="r130_m150" to="m150_c130" fromLane="1" toLane="1" via=":m150_0_0" dir="s" state="M"/>
    <connection from="r130_m150" to="m150_b150" fromLane="1" toLane="1" via=":m150_1_0" dir="l" state="m"/>
    <connection from="r130_ne" to="ne.r130.t150" fromLane="1" toLane="1" via=":ne.r130_0_0" dir="s" state="M"/>
    <connection from="r130_se" to="se.r130.b150" fromLane="1" toLane="1" via=":se.r130_0_0" dir="s" state="M"/>
    <connection from="se.b150.r130" to="se_r130" fromLane="1" toLane="1" via=":se.r130_1_0" dir="s" state="M"/>
    <connection from="se.r130.b150" to="se_b150" fromLane="1" toLane="1" via=":se.b150_0_0" dir="s" state="M"/>
    <connection from="se_b150" to="b150_m150" fromLane="1" toLane="1" via=":b150_2_0" tl="b150" linkIndex="2" dir="r" state="o"/>
    <connection from="se_b150" to="b150_b100" fromLane="1" toLane="1" via=":b150_3_0" tl="b150" linkIndex="3" dir="s" state="o"/>
    <connection from="se_r130" to="r130_ne" fromLane="1" toLane="1" via=":r130_2_0" tl="r130" linkIndex="2" dir="s" state="o"/>
    <connection from="se_r130" to="r130_m150" fromLane="1" toLane="1" via=":r130_3_0" tl="r130" linkIndex="3" dir="l" state="o"/>
    <connection from="sw.b50.l70" to="sw_l70" fromLane="1" toLane="1" via=":sw.l70_1_0" dir="s" state="M"/>
    <connection from="sw.l70.b50" to="sw_b50" fromLane="1" toLane="1" via=":sw.b50_1_0" dir="s" state="M"/>
    <connection from="sw_b50" to="b50_b100" fromLane="1" toLane="1" via=":b50_1_0" dir="s" state="M"/>
    <connection from="sw_l70" to="l70_m50" fromLane="1" toLane="1" via=":l70_4_0" tl="l70" linkIndex="4" dir="r" state="o"/>
    <connection from="sw_l70" to="l70_nw" fromLane="1" toLane="1" via=":l70_5_0" tl="l70" linkIndex="5" dir="s" state="o"/>
    <connection from="t100_c130" to="c130_c70" fromLane="1" toLane="1" via=":c130_0_0" tl="c130" linkIndex="0" dir="s" state="o"/>
    <connection from="t100_c130" to="c130_m150" fromLane="1" toLane="1" via=":c130_1_0" tl="c130" linkIndex="1" dir="l" state="o"/>
    <connection from="t100_t150" to="t150_ne" fromLane="1" toLane="1" via=":t150_1_0" dir="s" state="M"/>
    <connection from="t100_t50" to="t50_nw" fromLane="1" toLane="1" via=":t50_0_0" tl="t50" linkIndex="0" dir="s" state="o"/>
    <connection from="t100_t50" to="t50_m50" fromLane="1" toLane="1" via=":t50_1_0" tl="t50" linkIndex="1" dir="l" state="o"/>
    <connection from="t150_ne" to="ne.t150.r130" fromLane="1" toLane="1" via=":ne.t150_1_0" dir="s" state="M"/>
    <connection from="t150_t100" to="t100_t50" fromLane="1" toLane="1" via=":t100_0_0" tl="t100" linkIndex="0" dir="s" state="o"/>
    <connection from="t150_t100" to="t100_c130" fromLane="1" toLane="1" via=":t100_1_0" tl="t100" linkIndex="1" dir="l" state="o"/>
    <connection from="t50_m50" to="m50_l70" fromLane="1" toLane="1" via=":m50_0_0" dir="r" state="m"/>
    <connection from="t50_m50" to="m50_c70" fromLane="1" toLane="1" via=":m50_1_0" dir="l" state="m"/>
    <connection from="t50_nw" to="nw.t50.l70" fromLane="1" toLane="1" via=":nw.t50_0_0" dir="s" state="M"/>
    <connection from="t50_t100" to="t100_c130" fromLane="1" toLane="1" via=":t100_4_0" tl="t100" linkIndex="4" dir="r" state="o"/>
    <connection from="t50_t100" to="t100_t150" fromLane="1" toLane="1" via=":t100_5_0" tl="t100" linkIndex="5" dir="s" state="o"/>

    <connection from=":b100_0" to="b100_b50" fromLane="0" toLane="1" via=":b100_6_0" dir="r" state="m"/>
    <connection from=":b100_6" to="b100_b50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b100_1" to="b100_b150" fromLane="0" toLane="1" via=":b100_7_0" dir="l" state="m"/>
    <connection from=":b100_7" to="b100_b150" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b100_2" to="b100_c70" fromLane="0" toLane="1" via=":b100_8_0" dir="r" state="m"/>
    <connection from=":b100_8" to="b100_c70" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b100_3" to="b100_b50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b100_4" to="b100_b150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b100_5" to="b100_c70" fromLane="0" toLane="1" via=":b100_9_0" dir="l" state="m"/>
    <connection from=":b100_9" to="b100_c70" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b150_0" to="b150_b100" fromLane="0" toLane="1" via=":b150_6_0" dir="r" state="m"/>
    <connection from=":b150_6" to="b150_b100" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b150_1" to="b150_se" fromLane="0" toLane="1" via=":b150_7_0" dir="l" state="m"/>
    <connection from=":b150_7" to="b150_se" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b150_2" to="b150_m150" fromLane="0" toLane="1" via=":b150_8_0" dir="r" state="m"/>
    <connection from=":b150_8" to="b150_m150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b150_3" to="b150_b100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b150_4" to="b150_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b150_5" to="b150_m150" fromLane="0" toLane="1" via=":b150_9_0" dir="l" state="m"/>
    <connection from=":b150_9" to="b150_m150" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":l70_2" to="l70_nw" fromLane="0" toLane="1" via=":l70_7_0" dir="r" state="m"/>
    <connection from=":l70_7" to="l70_nw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l70_3" to="l70_sw" fromLane="0" toLane="1" via=":l70_8_0" dir="l" state="m"/>
    <connection from=":l70_8" to="l70_sw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l70_4" to="l70_m50" fromLane="0" toLane="1" via=":l70_9_0" dir="r" state="m"/>
    <connection from=":l70_9" to="l70_m50" fromLane="0" toLane="1" dir="r" state="m"/>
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
    <connection from=":ne.r130_0" to="ne.r130.t150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ne.r130_1" to="ne_r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ne.t150_0" to="ne_t150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ne.t150_1" to="ne.t150.r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.l70_0" to="nw_l70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.l70_1" to="nw.l70.t50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.t50_0" to="nw.t50.l70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.t50_1" to="nw_t50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r130_0" to="r130_m150" fromLane="0" toLane="1" via=":r130_6_0" dir="r" state="m"/>
    <connection from=":r130_6" to="r130_m150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r130_1" to="r130_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r130_2" to="r130_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r130_3" to="r130_m150" fromLane="0" toLane="1" via=":r130_7_0" dir="l" state="m"/>
    <connection from=":r130_7" to="r130_m150" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r130_4" to="r130_se" fromLane="0" toLane="1" via=":r130_8_0" dir="r" state="m"/>
    <connection from=":r130_8" to="r130_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r130_5" to="r130_ne" fromLane="0" toLane="1" via=":r130_9_0" dir="l" state="m"/>
    <connection from=":r130_9" to="r130_ne" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":se.b150_0" to="se_b150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se.b150_1" to="se.b150.r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se.r130_0" to="se.r130.b150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se.r130_1" to="se_r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw.b50_0" to="sw.b50.l70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw.b50_1" to="sw_b50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw.l70_0" to="sw.l70.b50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw.l70_1" to="sw_l70" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t100_0" to="t100_t50" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t100_1" to="t100_c130" fromLane="0" toLane="1" via=":t100_6_0" dir="l" state="m"/>
    <connection from=":t100_6" to="t100_c130" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t100_2" to="t100_t150" fromLane="0" toLane="1" via=":t100_7_0" dir="r" state="m"/>
    <connection from=":t100_7" to="t100_t150" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t100_3" to="t100_t50" fromLane="0" toLane="1" via=":t100_8_0" dir="l" state="m"/>
    <connection from=":t100_8" to="t100_t50" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t100_4" to="t100_c130" fromLane="0" toLane="1" via=":t100_9_0" dir="r" state="m"/>
    <connection from=":t100_9" to="t100_c130" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t100_5" to="t100_t150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t150_0" to="t150_t100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t150_1" to="t150_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t50_0" to="t50_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t50_1" to="t50_m50" fromLane="0" toLane="1" via=":t50_6_0" dir="l" state="m"/>
    <connection from=":t50_6" to="t50_m50" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t50_2" to="t50_t100" fromLane="0" toLane="1" via=":t50_7_0" dir="r" state="m"/>
    <connection from=":t50_7" to="t50_t100" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t50_3" to="t50_nw" fromLane="0" toLane="1" via=":t50_8_0" dir="l" state="m"/>
    <connection from=":t50_8" to="t50_nw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t50_4" to="t50_m50" fromLane="0" toLane="1" via=":t50_9_0" dir="r" state="m"/>
    <connection from=":t50_9" to="t50_m50" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t50_5" to="t50_t100" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":b100_c0" to=":b100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_c1" to=":b100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_c2" to=":b100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_w0" to=":b100_c2" fromLane="0" toLane="0" tl="b100" linkIndex="8" dir="s" state="M"/>
    <connection from=":b100_w0" to="b100_b50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c70_b100" to=":b100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_w1" to=":b100_c0" fromLane="0" toLane="0" tl="b100" linkIndex="6" dir="s" state="M"/>
    <connection from=":b100_w1" to="b100_c70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b150_b100" to=":b100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b100_w2" to=":b100_c1" fromLane="0" toLane="0" tl="b100" linkIndex="7" dir="s" state="M"/>
    <connection from=":b100_w2" to="b100_b150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b50_b100" to=":b100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_c0" to=":b150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_c1" to=":b150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_c2" to=":b150_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_w0" to=":b150_c2" fromLane="0" toLane="0" tl="b150" linkIndex="8" dir="s" state="M"/>
    <connection from=":b150_w0" to="b150_b100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m150_b150" to=":b150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_w1" to=":b150_c0" fromLane="0" toLane="0" tl="b150" linkIndex="6" dir="s" state="M"/>
    <connection from=":b150_w1" to="b150_m150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_b150" to=":b150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b150_w2" to=":b150_c1" fromLane="0" toLane="0" tl="b150" linkIndex="7" dir="s" state="M"/>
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
    <connection from=":l70_w0" to=":l70_c2" fromLane="0" toLane="0" tl="l70" linkIndex="8" dir="s" state="M"/>
    <connection from=":l70_w0" to="l70_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_l70" to=":l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_w1" to=":l70_c0" fromLane="0" toLane="0" tl="l70" linkIndex="6" dir="s" state="M"/>
    <connection from=":l70_w1" to="l70_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m50_l70" to=":l70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l70_w2" to=":l70_c1" fromLane="0" toLane="0" tl="l70" linkIndex="7" dir="s" state="M"/>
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
    <connection from=":ne.r130_c0" to=":ne.r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne.r130_w0" to="ne.r130.t150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130_ne" to=":ne.r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne.r130_w1" to=":ne.r130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ne.r130_w1" to="ne_r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne.t150.r130" to=":ne.r130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne.t150_c0" to=":ne.t150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne.t150_w0" to="ne_t150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne.r130.t150" to=":ne.t150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne.t150_w1" to=":ne.t150_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ne.t150_w1" to="ne.t150.r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t150_ne" to=":ne.t150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.l70_c0" to=":nw.l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.l70_w0" to="nw_l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw.t50.l70" to=":nw.l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.l70_w1" to=":nw.l70_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw.l70_w1" to="nw.l70.t50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l70_nw" to=":nw.l70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.t50_c0" to=":nw.t50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.t50_w0" to="nw.t50.l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t50_nw" to=":nw.t50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.t50_w1" to=":nw.t50_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw.t50_w1" to="nw_t50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw.l70.t50" to=":nw.t50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_c0" to=":r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_c1" to=":r130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_c2" to=":r130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_w0" to=":r130_c2" fromLane="0" toLane="0" tl="r130" linkIndex="8" dir="s" state="M"/>
    <connection from=":r130_w0" to="r130_m150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_r130" to=":r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_w1" to=":r130_c0" fromLane="0" toLane="0" tl="r130" linkIndex="6" dir="s" state="M"/>
    <connection from=":r130_w1" to="r130_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_r130" to=":r130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r130_w2" to=":r130_c1" fromLane="0" toLane="0" tl="r130" linkIndex="7" dir="s" state="M"/>
    <connection from=":r130_w2" to="r130_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m150_r130" to=":r130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se.b150_c0" to=":se.b150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se.b150_w0" to="se_b150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se.r130.b150" to=":se.b150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se.b150_w1" to=":se.b150_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se.b150_w1" to="se.b150.r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b150_se" to=":se.b150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se.r130_c0" to=":se.r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se.r130_w0" to="se.r130.b150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130_se" to=":se.r130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se.r130_w1" to=":se.r130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se.r130_w1" to="se_r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se.b150.r130" to=":se.r130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw.b50_c0" to=":sw.b50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw.b50_w0" to="sw.b50.l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b50_sw" to=":sw.b50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw.b50_w1" to=":sw.b50_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw.b50_w1" to="sw_b50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw.l70.b50" to=":sw.b50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw.l70_c0" to=":sw.l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw.l70_w0" to="sw.l70.b50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l70_sw" to=":sw.l70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw.l70_w1" to=":sw.l70_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw.l70_w1" to="sw_l70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw.b50.l70" to=":sw.l70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_c0" to=":t100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_c1" to=":t100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_c2" to=":t100_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_w0" to=":t100_c2" fromLane="0" toLane="0" tl="t100" linkIndex="8" dir="s" state="M"/>
    <connection from=":t100_w0" to="t100_t50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t150_t100" to=":t100_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_w1" to=":t100_c0" fromLane="0" toLane="0" tl="t100" linkIndex="6" dir="s" state="M"/>
    <connection from=":t100_w1" to="t100_t150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c130_t100" to=":t100_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t100_w2" to=":t100_c1" fromLane="0" toLane="0" tl="t100" linkIndex="7" dir="s" state="M"/>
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
    <connection from=":t50_w0" to=":t50_c2" fromLane="0" toLane="0" tl="t50" linkIndex="8" dir="s" state="M"/>
    <connection from=":t50_w0" to="t50_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t100_t50" to=":t50_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_w1" to=":t50_c0" fromLane="0" toLane="0" tl="t50" linkIndex="6" dir="s" state="M"/>
    <connection from=":t50_w1" to="t50_t100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m50_t50" to=":t50_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t50_w2" to=":t50_c1" fromLane="0" toLane="0" tl="t50" linkIndex="7" dir="s" state="M"/>
    <connection from=":t50_w2" to="t50_m50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_t50" to=":t50_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
