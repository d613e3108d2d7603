<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,330.00" origBoundary="0.00,0.00,400.00,330.00" projParameter="!"/>

    <edge id=":b130_0" function="internal">
        <lane id=":b130_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="128.40,7.20 128.05,4.75 127.00,3.00 125.25,1.95 122.80,1.60"/>
    </edge>
    <edge id=":b130_1" function="internal">
        <lane id=":b130_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="128.40,7.20 128.95,3.35 130.60,0.60 133.35,-1.05 137.20,-1.60"/>
    </edge>
    <edge id=":b130_2" function="internal">
        <lane id=":b130_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="137.20,1.60 134.75,1.95 133.00,3.00 132.88,3.20"/>
    </edge>
    <edge id=":b130_3" function="internal">
        <lane id=":b130_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="137.20,1.60 122.80,1.60"/>
    </edge>
    <edge id=":b130_6" function="internal">
        <lane id=":b130_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="132.88,3.20 131.95,4.75 131.60,7.20"/>
    </edge>
    <edge id=":b130_4" function="internal">
        <lane id=":b130_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="122.80,-1.60 137.20,-1.60"/>
    </edge>
    <edge id=":b130_5" function="internal">
        <lane id=":b130_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="122.80,-1.60 126.65,-1.05 126.80,-0.96"/>
    </edge>
    <edge id=":b130_7" function="internal">
        <lane id=":b130_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="126.80,-0.96 129.40,0.60 131.05,3.35 131.60,7.20"/>
    </edge>
    <edge id=":b130_c0" function="crossing" crossingEdges="b130_v130_110 v130_110_b130">
        <lane id=":b130_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.20,5.20 126.80,5.20" outlineShape="133.30,7.20 126.70,7.20 122.80,3.20 122.80,5.20 124.80,7.20 126.80,7.20 122.80,3.20 137.20,3.20 135.98,3.31 134.98,3.64 134.20,4.20 133.64,4.98 133.31,5.98"/>
    </edge>
    <edge id=":b130_c1" function="crossing" crossingEdges="b130_b270 b270_b130">
        <lane id=":b130_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.20,-3.20 135.20,3.20" outlineShape="137.20,-3.20 137.20,3.30 137.20,3.20 135.98,3.31 134.98,3.64 134.20,4.20 133.64,4.98 133.53,5.31 133.20,3.20 133.20,-3.20"/>
    </edge>
    <edge id=":b130_c2" function="crossing" crossingEdges="b130_c00 c00_b130">
        <lane id=":b130_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="124.80,3.20 124.80,-3.20" outlineShape="122.80,3.20 122.80,-3.20 126.80,-5.20 122.80,-5.20 122.80,-3.20 126.80,-3.20 126.80,3.20 126.47,5.31 126.36,4.98 125.80,4.20 125.02,3.64 124.02,3.31"/>
    </edge>
    <edge id=":b130_w0" function="walkingarea">
        <lane id=":b130_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="122.80,3.20 122.80,5.20 124.80,7.20 126.80,7.20 126.69,5.98 126.36,4.98 125.80,4.20 125.02,3.64 124.02,3.31"/>
    </edge>
    <edge id=":b130_w1" function="walkingarea">
        <lane id=":b130_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="133.20,7.20 135.20,7.20 137.20,5.20 137.20,3.20 135.98,3.31 134.98,3.64 134.20,4.20 133.64,4.98 133.31,5.98"/>
    </edge>
    <edge id=":b130_w2" function="walkingarea">
        <lane id=":b130_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="133.20,-3.20 137.20,-3.20 137.20,-5.20 122.80,-5.20 122.80,-3.20 126.80,-3.20"/>
    </edge>
    <edge id=":b270_0" function="internal">
        <lane id=":b270_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="268.40,7.20 268.05,4.75 267.00,3.00 265.25,1.95 262.80,1.60"/>
    </edge>
    <edge id=":b270_1" function="internal">
        <lane id=":b270_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="268.40,7.20 268.95,3.35 270.60,0.60 273.35,-1.05 277.20,-1.60"/>
    </edge>
    <edge id=":b270_2" function="internal">
        <lane id=":b270_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="277.20,1.60 274.75,1.95 273.00,3.00 272.88,3.20"/>
    </edge>
    <edge id=":b270_3" function="internal">
        <lane id=":b270_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="277.20,1.60 262.80,1.60"/>
    </edge>
    <edge id=":b270_6" function="internal">
        <lane id=":b270_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="272.88,3.20 271.95,4.75 271.60,7.20"/>
    </edge>
    <edge id=":b270_4" function="internal">
        <lane id=":b270_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="262.80,-1.60 277.20,-1.60"/>
    </edge>
    <edge id=":b270_5" function="internal">
        <lane id=":b270_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="262.80,-1.60 266.65,-1.05 266.80,-0.96"/>
    </edge>
    <edge id=":b270_7" function="internal">
        <lane id=":b270_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="266.80,-0.96 269.40,0.60 271.05,3.35 271.60,7.20"/>
    </edge>
    <edge id=":b270_c0" function="crossing" crossingEdges="b270_v270_110 v270_110_b270">
        <lane id=":b270_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,5.20 266.80,5.20" outlineShape="273.20,7.20 266.70,7.20 262.80,3.20 262.80,5.20 264.80,7.20 266.60,7.20 262.80,3.20 277.20,3.20 275.98,3.31 274.98,3.64 274.20,4.20 273.64,4.98 273.31,5.98"/>
    </edge>
    <edge id=":b270_c1" function="crossing" crossingEdges="b270_c10 c10_b270">
        <lane id=":b270_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,-3.20 275.20,3.20" outlineShape="277.20,-3.20 277.20,3.20 275.98,3.31 274.98,3.64 274.20,4.20 273.64,4.98 273.53,5.31 273.20,3.20 273.20,-3.20"/>
    </edge>
    <edge id=":b270_c2" function="crossing" crossingEdges="b270_b130 b130_b270">
        <lane id=":b270_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,3.20 264.80,-3.20" outlineShape="262.80,3.20 262.80,-3.20 266.80,-5.20 262.80,-5.20 262.80,-3.20 266.80,-3.20 266.80,3.20 266.47,5.31 266.36,4.98 265.80,4.20 265.02,3.64 264.02,3.31"/>
    </edge>
    <edge id=":b270_w0" function="walkingarea">
        <lane id=":b270_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,3.20 262.80,5.20 264.80,7.20 266.80,7.20 266.69,5.98 266.36,4.98 265.80,4.20 265.02,3.64 264.02,3.31"/>
    </edge>
    <edge id=":b270_w1" function="walkingarea">
        <lane id=":b270_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="273.20,7.20 275.20,7.20 277.20,5.20 277.20,3.20 275.98,3.31 274.98,3.64 274.20,4.20 273.64,4.98 273.31,5.98"/>
    </edge>
    <edge id=":b270_w2" function="walkingarea">
        <lane id=":b270_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="273.20,-3.20 277.20,-3.20 277.20,-5.20 262.80,-5.20 262.80,-3.20 266.80,-3.20"/>
    </edge>
    <edge id=":c00_0" function="internal">
        <lane id=":c00_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":c00_1" function="internal">
        <lane id=":c00_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
    </edge>
    <edge id=":c00_c0" function="crossing" crossingEdges="c00_l165 l165_c00">
        <lane id=":c00_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.20,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":c00_w0" function="walkingarea">
        <lane id=":c00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":c00_w1" function="walkingarea">
        <lane id=":c00_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":c01_0" function="internal">
        <lane id=":c01_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,331.60 2.22,331.18 0.10,329.90 -1.17,327.78 -1.60,324.80"/>
    </edge>
    <edge id=":c01_1" function="internal">
        <lane id=":c01_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,324.80 1.82,326.38 2.50,327.50 3.62,328.17 5.20,328.40"/>
    </edge>
    <edge id=":c01_c0" function="crossing" crossingEdges="c01_t130 t130_c01">
        <lane id=":c01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,326.80 3.20,333.20" outlineShape="5.20,326.80 5.20,333.20 1.20,334.64 2.02,334.91 5.20,335.20 5.20,333.20 1.20,333.20 1.20,326.80 3.20,324.80 3.26,325.41 3.42,325.91 3.70,326.30 4.09,326.58 4.59,326.74"/>
    </edge>
    <edge id=":c01_w0" function="walkingarea">
        <lane id=":c01_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,324.80 -5.20,324.80 -4.91,327.98 -4.04,330.58 -2.60,332.60 -0.58,334.04 2.02,334.91 5.20,335.20 5.20,333.20 2.63,332.97 0.53,332.27 -1.10,331.10 -2.27,329.47 -2.97,327.37"/>
    </edge>
    <edge id=":c01_w1" function="walkingarea">
        <lane id=":c01_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,326.80 5.20,324.80 3.20,324.80 3.26,325.41 3.42,325.91 3.70,326.30 4.09,326.58 4.59,326.74"/>
    </edge>
    <edge id=":c10_0" function="internal">
        <lane id=":c10_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="398.40,5.20 398.18,3.62 397.50,2.50 396.38,1.82 394.80,1.60"/>
    </edge>
    <edge id=":c10_1" function="internal">
        <lane id=":c10_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="394.80,-1.60 397.78,-1.18 399.90,0.10 401.18,2.22 401.60,5.20"/>
    </edge>
    <edge id=":c10_c0" function="crossing" crossingEdges="c10_r220 r220_c10">
        <lane id=":c10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,3.20 396.80,3.20" outlineShape="403.20,5.20 396.70,5.20 394.80,3.20 394.80,5.20 396.80,5.20 396.80,1.20 403.20,1.20 404.64,1.20 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":c10_w0" function="walkingarea">
        <lane id=":c10_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="394.80,3.20 394.80,5.20 396.80,5.20 396.74,4.59 396.58,4.09 396.30,3.70 395.91,3.42 395.41,3.26"/>
    </edge>
    <edge id=":c10_w1" function="walkingarea">
        <lane id=":c10_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="403.20,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":c11_0" function="internal">
        <lane id=":c11_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="401.60,324.80 401.18,327.78 399.90,329.90 397.78,331.18 394.80,331.60"/>
    </edge>
    <edge id=":c11_1" function="internal">
        <lane id=":c11_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="394.80,328.40 396.38,328.18 397.50,327.50 398.17,326.38 398.40,324.80"/>
    </edge>
    <edge id=":c11_c0" function="crossing" crossingEdges="c11_r220 r220_c11">
        <lane id=":c11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,326.80 403.20,326.80" outlineShape="396.80,324.80 403.20,324.80 404.64,328.80 404.91,327.98 405.20,324.80 403.20,324.80 403.20,328.80 396.80,328.80 394.80,326.80 395.41,326.74 395.91,326.58 396.30,326.30 396.58,325.91 396.74,325.41"/>
    </edge>
    <edge id=":c11_w0" function="walkingarea">
        <lane id=":c11_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="394.80,333.20 394.80,335.20 397.98,334.91 400.58,334.04 402.60,332.60 404.04,330.58 404.91,327.98 405.20,324.80 403.20,324.80 402.97,327.37 402.27,329.47 401.10,331.10 399.47,332.27 397.37,332.97"/>
    </edge>
    <edge id=":c11_w1" function="walkingarea">
        <lane id=":c11_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="396.80,324.80 394.80,324.80 394.80,326.80 395.41,326.74 395.91,326.58 396.30,326.30 396.58,325.91 396.74,325.41"/>
    </edge>
    <edge id=":l165_0" function="internal">
        <lane id=":l165_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="-1.60,172.20 -1.60,157.80"/>
    </edge>
    <edge id=":l165_1" function="internal">
        <lane id=":l165_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-1.60,172.20 -1.05,168.35 -0.96,168.20"/>
    </edge>
    <edge id=":l165_6" function="internal">
        <lane id=":l165_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-0.96,168.20 0.60,165.60 3.35,163.95 7.20,163.40"/>
    </edge>
    <edge id=":l165_2" function="internal">
        <lane id=":l165_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="7.20,166.60 4.75,166.95 3.00,168.00 1.95,169.75 1.60,172.20"/>
    </edge>
    <edge id=":l165_3" function="internal">
        <lane id=":l165_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="7.20,166.60 3.35,166.05 0.60,164.40 -1.05,161.65 -1.60,157.80"/>
    </edge>
    <edge id=":l165_4" function="internal">
        <lane id=":l165_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,157.80 1.95,160.25 3.00,162.00 3.20,162.12"/>
    </edge>
    <edge id=":l165_5" function="internal">
        <lane id=":l165_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="1.60,157.80 1.60,172.20"/>
    </edge>
    <edge id=":l165_7" function="internal">
        <lane id=":l165_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,162.12 4.75,163.05 7.20,163.40"/>
    </edge>
    <edge id=":l165_c0" function="crossing" crossingEdges="l165_c01 c01_l165">
        <lane id=":l165_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,170.20 -3.20,170.20" outlineShape="3.20,172.20 -3.20,172.20 -3.20,168.20 7.20,168.20 5.98,168.31 4.98,168.64 4.20,169.20 3.64,169.98 3.31,170.98"/>
    </edge>
    <edge id=":l165_c1" function="crossing" crossingEdges="l165_v130_165 v130_165_l165">
        <lane id=":l165_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.20,161.80 5.20,168.20" outlineShape="7.20,161.70 7.20,168.30 3.20,172.20 5.20,172.20 7.20,170.20 7.20,168.20 3.20,172.20 3.20,157.80 3.31,159.02 3.64,160.02 4.20,160.80 4.98,161.36 5.98,161.69"/>
    </edge>
    <edge id=":l165_c2" function="crossing" crossingEdges="l165_c00 c00_l165">
        <lane id=":l165_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,159.80 3.20,159.80" outlineShape="-3.20,157.80 3.20,157.80 3.31,159.02 3.64,160.02 4.20,160.80 4.98,161.36 5.31,161.47 3.20,161.80 -3.20,161.80"/>
    </edge>
    <edge id=":l165_w0" function="walkingarea">
        <lane id=":l165_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="-3.20,161.80 -3.20,157.80 -5.20,157.80 -5.20,172.20 -3.20,172.20 -3.20,168.20"/>
    </edge>
    <edge id=":l165_w1" function="walkingarea">
        <lane id=":l165_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,172.20 5.20,172.20 7.20,170.20 7.20,168.20 5.98,168.31 4.98,168.64 4.20,169.20 3.64,169.98 3.31,170.98"/>
    </edge>
    <edge id=":l165_w2" function="walkingarea">
        <lane id=":l165_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,161.80 7.20,159.80 5.20,157.80 3.20,157.80 3.31,159.02 3.64,160.02 4.20,160.80 4.98,161.36 5.98,161.69"/>
    </edge>
    <edge id=":r220_0" function="internal">
        <lane id=":r220_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="398.40,227.20 398.05,224.75 397.00,223.00 396.80,222.88"/>
    </edge>
    <edge id=":r220_1" function="internal">
        <lane id=":r220_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="398.40,227.20 398.40,212.80"/>
    </edge>
    <edge id=":r220_6" function="internal">
        <lane id=":r220_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="396.80,222.88 395.25,221.95 392.80,221.60"/>
    </edge>
    <edge id=":r220_2" function="internal">
        <lane id=":r220_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="401.60,212.80 401.60,227.20"/>
    </edge>
    <edge id=":r220_3" function="internal">
        <lane id=":r220_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="401.60,212.80 401.05,216.65 400.96,216.80"/>
    </edge>
    <edge id=":r220_7" function="internal">
        <lane id=":r220_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="400.96,216.80 399.40,219.40 396.65,221.05 392.80,221.60"/>
    </edge>
    <edge id=":r220_4" function="internal">
        <lane id=":r220_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="392.80,218.40 395.25,218.05 397.00,217.00 398.05,215.25 398.40,212.80"/>
    </edge>
    <edge id=":r220_5" function="internal">
        <lane id=":r220_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="392.80,218.40 396.65,218.95 399.40,220.60 401.05,223.35 401.60,227.20"/>
    </edge>
    <edge id=":r220_c0" function="crossing" crossingEdges="r220_c11 c11_r220">
        <lane id=":r220_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,225.20 396.80,225.20" outlineShape="403.20,227.20 396.80,227.20 392.80,223.20 392.80,225.20 394.80,227.20 396.80,227.20 392.80,223.20 403.20,223.20"/>
    </edge>
    <edge id=":r220_c1" function="crossing" crossingEdges="r220_c10 c10_r220">
        <lane id=":r220_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,214.80 403.20,214.80" outlineShape="396.80,212.80 403.20,212.80 403.20,216.80 392.80,216.80 394.02,216.69 395.02,216.36 395.80,215.80 396.36,215.02 396.69,214.02"/>
    </edge>
    <edge id=":r220_c2" function="crossing" crossingEdges="r220_v270_220 v270_220_r220">
        <lane id=":r220_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="394.80,223.20 394.80,216.80" outlineShape="392.80,223.30 392.80,216.70 396.80,212.80 394.80,212.80 392.80,214.80 392.80,216.80 396.80,212.80 396.80,227.20 396.69,225.98 396.36,224.98 395.80,224.20 395.02,223.64 394.02,223.31"/>
    </edge>
    <edge id=":r220_w0" function="walkingarea">
        <lane id=":r220_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="392.80,223.20 392.80,225.20 394.80,227.20 396.80,227.20 396.69,225.98 396.36,224.98 395.80,224.20 395.02,223.64 394.02,223.31"/>
    </edge>
    <edge id=":r220_w1" function="walkingarea">
        <lane id=":r220_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="403.20,223.20 403.20,227.20 405.20,227.20 405.20,212.80 403.20,212.80 403.20,216.80"/>
    </edge>
    <edge id=":r220_w2" function="walkingarea">
        <lane id=":r220_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="396.80,212.80 394.80,212.80 392.80,214.80 392.80,216.80 394.02,216.69 395.02,216.36 395.80,215.80 396.36,215.02 396.69,214.02"/>
    </edge>
    <edge id=":t130_0" function="internal">
        <lane id=":t130_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="137.20,331.60 122.80,331.60"/>
    </edge>
    <edge id=":t130_1" function="internal">
        <lane id=":t130_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="137.20,331.60 133.35,331.05 133.20,330.96"/>
    </edge>
    <edge id=":t130_6" function="internal">
        <lane id=":t130_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="133.20,330.96 130.60,329.40 128.95,326.65 128.40,322.80"/>
    </edge>
    <edge id=":t130_2" function="internal">
        <lane id=":t130_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="131.60,322.80 131.95,325.25 133.00,327.00 134.75,328.05 137.20,328.40"/>
    </edge>
    <edge id=":t130_3" function="internal">
        <lane id=":t130_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="131.60,322.80 131.05,326.65 129.40,329.40 126.65,331.05 122.80,331.60"/>
    </edge>
    <edge id=":t130_4" function="internal">
        <lane id=":t130_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="122.80,328.40 125.25,328.05 127.00,327.00 127.12,326.80"/>
    </edge>
    <edge id=":t130_5" function="internal">
        <lane id=":t130_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="122.80,328.40 137.20,328.40"/>
    </edge>
    <edge id=":t130_7" function="internal">
        <lane id=":t130_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="127.12,326.80 128.05,325.25 128.40,322.80"/>
    </edge>
    <edge id=":t130_c0" function="crossing" crossingEdges="t130_t270 t270_t130">
        <lane id=":t130_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.20,326.80 135.20,333.20" outlineShape="137.20,326.80 137.20,333.20 133.20,333.20 133.20,322.80 133.31,324.02 133.64,325.02 134.20,325.80 134.98,326.36 135.98,326.69"/>
    </edge>
    <edge id=":t130_c1" function="crossing" crossingEdges="t130_v130_240 v130_240_t130">
        <lane id=":t130_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="126.80,324.80 133.20,324.80" outlineShape="126.70,322.80 133.30,322.80 133.31,324.02 133.64,325.02 134.20,325.80 134.98,326.36 135.31,326.47 133.20,326.80 126.80,326.80 124.69,326.47 125.02,326.36 125.80,325.80 126.36,325.02 126.69,324.02"/>
    </edge>
    <edge id=":t130_c2" function="crossing" crossingEdges="t130_c01 c01_t130">
        <lane id=":t130_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="124.80,333.20 124.80,326.80" outlineShape="122.80,333.20 122.80,326.80 126.80,322.80 124.80,322.80 122.80,324.80 122.80,326.80 126.80,322.80 126.80,333.20"/>
    </edge>
    <edge id=":t130_w0" function="walkingarea">
        <lane id=":t130_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="126.80,333.20 122.80,333.20 122.80,335.20 137.20,335.20 137.20,333.20 133.20,333.20"/>
    </edge>
    <edge id=":t130_w1" function="walkingarea">
        <lane id=":t130_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="137.20,326.80 137.20,324.80 135.20,322.80 133.20,322.80 133.31,324.02 133.64,325.02 134.20,325.80 134.98,326.36 135.98,326.69"/>
    </edge>
    <edge id=":t130_w2" function="walkingarea">
        <lane id=":t130_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="126.80,322.80 124.80,322.80 122.80,324.80 122.80,326.80 124.02,326.69 125.02,326.36 125.80,325.80 126.36,325.02 126.69,324.02"/>
    </edge>
    <edge id=":t270_0" function="internal">
        <lane id=":t270_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="277.20,331.60 262.80,331.60"/>
    </edge>
    <edge id=":t270_1" function="internal">
        <lane id=":t270_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="277.20,331.60 273.35,331.05 273.20,330.96"/>
    </edge>
    <edge id=":t270_6" function="internal">
        <lane id=":t270_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="273.20,330.96 270.60,329.40 268.95,326.65 268.40,322.80"/>
    </edge>
    <edge id=":t270_2" function="internal">
        <lane id=":t270_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="271.60,322.80 271.95,325.25 273.00,327.00 274.75,328.05 277.20,328.40"/>
    </edge>
    <edge id=":t270_3" function="internal">
        <lane id=":t270_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="271.60,322.80 271.05,326.65 269.40,329.40 266.65,331.05 262.80,331.60"/>
    </edge>
    <edge id=":t270_4" function="internal">
        <lane id=":t270_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="262.80,328.40 265.25,328.05 267.00,327.00 267.12,326.80"/>
    </edge>
    <edge id=":t270_5" function="internal">
        <lane id=":t270_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="262.80,328.40 277.20,328.40"/>
    </edge>
    <edge id=":t270_7" function="internal">
        <lane id=":t270_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="267.12,326.80 268.05,325.25 268.40,322.80"/>
    </edge>
    <edge id=":t270_c0" function="crossing" crossingEdges="t270_c11 c11_t270">
        <lane id=":t270_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,326.80 275.20,333.20" outlineShape="277.20,326.80 277.20,333.20 273.20,333.20 273.20,322.80 273.31,324.02 273.64,325.02 274.20,325.80 274.98,326.36 275.98,326.69"/>
    </edge>
    <edge id=":t270_c1" function="crossing" crossingEdges="t270_v270_240 v270_240_t270">
        <lane id=":t270_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,324.80 273.20,324.80" outlineShape="266.80,322.80 273.20,322.80 277.20,326.80 277.20,324.80 275.20,322.80 273.20,322.80 277.20,326.80 262.80,326.80 264.02,326.69 265.02,326.36 265.80,325.80 266.36,325.02 266.69,324.02"/>
    </edge>
    <edge id=":t270_c2" function="crossing" crossingEdges="t270_t130 t130_t270">
        <lane id=":t270_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,333.20 264.80,326.80" outlineShape="262.80,333.20 262.80,326.80 266.80,322.80 264.80,322.80 262.80,324.80 262.80,326.80 266.80,322.80 266.80,333.20"/>
    </edge>
    <edge id=":t270_w0" function="walkingarea">
        <lane id=":t270_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="266.80,333.20 262.80,333.20 262.80,335.20 277.20,335.20 277.20,333.20 273.20,333.20"/>
    </edge>
    <edge id=":t270_w1" function="walkingarea">
        <lane id=":t270_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="277.20,326.80 277.20,324.80 275.20,322.80 273.20,322.80 273.31,324.02 273.64,325.02 274.20,325.80 274.98,326.36 275.98,326.69"/>
    </edge>
    <edge id=":t270_w2" function="walkingarea">
        <lane id=":t270_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,322.80 264.80,322.80 262.80,324.80 262.80,326.80 264.02,326.69 265.02,326.36 265.80,325.80 266.36,325.02 266.69,324.02"/>
    </edge>
    <edge id=":v130_110_0" function="internal">
        <lane id=":v130_110_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="128.40,117.20 128.40,102.80"/>
    </edge>
    <edge id=":v130_110_1" function="internal">
        <lane id=":v130_110_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="128.40,117.20 128.95,113.35 129.04,113.20"/>
    </edge>
    <edge id=":v130_110_6" function="internal">
        <lane id=":v130_110_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="129.04,113.20 130.60,110.60 133.35,108.95 137.20,108.40"/>
    </edge>
    <edge id=":v130_110_2" function="internal">
        <lane id=":v130_110_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="137.20,111.60 134.75,111.95 133.00,113.00 131.95,114.75 131.60,117.20"/>
    </edge>
    <edge id=":v130_110_3" function="internal">
        <lane id=":v130_110_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="137.20,111.60 133.35,111.05 130.60,109.40 128.95,106.65 128.40,102.80"/>
    </edge>
    <edge id=":v130_110_4" function="internal">
        <lane id=":v130_110_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="131.60,102.80 131.95,105.25 133.00,107.00 133.20,107.12"/>
    </edge>
    <edge id=":v130_110_5" function="internal">
        <lane id=":v130_110_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="131.60,102.80 131.60,117.20"/>
    </edge>
    <edge id=":v130_110_7" function="internal">
        <lane id=":v130_110_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="133.20,107.12 134.75,108.05 137.20,108.40"/>
    </edge>
    <edge id=":v130_110_c0" function="crossing" crossingEdges="v130_110_v130_165 v130_165_v130_110">
        <lane id=":v130_110_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.20,115.20 126.80,115.20" outlineShape="133.30,117.20 126.70,117.20 126.80,113.20 137.20,113.20 135.98,113.31 134.98,113.64 134.20,114.20 133.64,114.98 133.31,115.98"/>
    </edge>
    <edge id=":v130_110_c1" function="crossing" crossingEdges="v130_110_v270_110 v270_110_v130_110">
        <lane id=":v130_110_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.20,106.80 135.20,113.20" outlineShape="137.20,106.70 137.20,113.30 135.98,113.31 134.98,113.64 134.20,114.20 133.64,114.98 133.53,115.31 133.20,113.20 133.20,106.80 133.53,104.69 133.64,105.02 134.20,105.80 134.98,106.36 135.98,106.69"/>
    </edge>
    <edge id=":v130_110_c2" function="crossing" crossingEdges="v130_110_b130 b130_v130_110">
        <lane id=":v130_110_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="126.80,104.80 133.20,104.80" outlineShape="126.70,102.80 133.30,102.80 137.20,106.80 137.20,104.80 135.20,102.80 133.20,102.80 137.20,106.80 126.80,106.80"/>
    </edge>
    <edge id=":v130_110_w0" function="walkingarea">
        <lane id=":v130_110_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="126.80,106.80 126.80,102.80 124.80,102.80 124.80,117.20 126.80,117.20 126.80,113.20"/>
    </edge>
    <edge id=":v130_110_w1" function="walkingarea">
        <lane id=":v130_110_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="133.20,117.20 135.20,117.20 137.20,115.20 137.20,113.20 135.98,113.31 134.98,113.64 134.20,114.20 133.64,114.98 133.31,115.98"/>
    </edge>
    <edge id=":v130_110_w2" function="walkingarea">
        <lane id=":v130_110_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="137.20,106.80 137.20,104.80 135.20,102.80 133.20,102.80 133.31,104.02 133.64,105.02 134.20,105.80 134.98,106.36 135.98,106.69"/>
    </edge>
    <edge id=":v130_165_0" function="internal">
        <lane id=":v130_165_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="128.40,172.20 128.05,169.75 127.00,168.00 126.80,167.88"/>
    </edge>
    <edge id=":v130_165_1" function="internal">
        <lane id=":v130_165_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="128.40,172.20 128.40,157.80"/>
    </edge>
    <edge id=":v130_165_6" function="internal">
        <lane id=":v130_165_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="126.80,167.88 125.25,166.95 122.80,166.60"/>
    </edge>
    <edge id=":v130_165_2" function="internal">
        <lane id=":v130_165_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="131.60,157.80 131.60,172.20"/>
    </edge>
    <edge id=":v130_165_3" function="internal">
        <lane id=":v130_165_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="131.60,157.80 131.05,161.65 130.96,161.80"/>
    </edge>
    <edge id=":v130_165_7" function="internal">
        <lane id=":v130_165_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="130.96,161.80 129.40,164.40 126.65,166.05 122.80,166.60"/>
    </edge>
    <edge id=":v130_165_4" function="internal">
        <lane id=":v130_165_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="122.80,163.40 125.25,163.05 127.00,162.00 127.12,161.80"/>
    </edge>
    <edge id=":v130_165_5" function="internal">
        <lane id=":v130_165_5_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="122.80,163.40 126.65,163.95 129.40,165.60 130.96,168.20"/>
    </edge>
    <edge id=":v130_165_8" function="internal">
        <lane id=":v130_165_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="127.12,161.80 128.05,160.25 128.40,157.80"/>
    </edge>
    <edge id=":v130_165_9" function="internal">
        <lane id=":v130_165_9_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="130.96,168.20 131.05,168.35 131.60,172.20"/>
    </edge>
    <edge id=":v130_165_c0" function="crossing" crossingEdges="v130_165_v130_240 v130_240_v130_165">
        <lane id=":v130_165_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.20,170.20 126.80,170.20" outlineShape="133.30,172.20 126.70,172.20 126.69,170.98 126.36,169.98 125.80,169.20 125.02,168.64 124.69,168.53 126.80,168.20 133.20,168.20"/>
    </edge>
    <edge id=":v130_165_c1" function="crossing" crossingEdges="v130_165_v130_110 v130_110_v130_165">
        <lane id=":v130_165_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="126.80,159.80 133.20,159.80" outlineShape="126.70,157.80 133.30,157.80 135.20,161.80 135.20,157.80 133.20,157.80 133.20,161.80 126.80,161.80 124.69,161.47 125.02,161.36 125.80,160.80 126.36,160.02 126.69,159.02"/>
    </edge>
    <edge id=":v130_165_c2" function="crossing" crossingEdges="v130_165_l165 l165_v130_165">
        <lane id=":v130_165_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="124.80,168.20 124.80,161.80" outlineShape="122.80,168.30 122.80,161.70 126.80,157.80 124.80,157.80 122.80,159.80 122.80,161.80 126.80,157.80 126.80,172.20 126.69,170.98 126.36,169.98 125.80,169.20 125.02,168.64 124.02,168.31"/>
    </edge>
    <edge id=":v130_165_w0" function="walkingarea">
        <lane id=":v130_165_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="122.80,168.20 122.80,170.20 124.80,172.20 126.80,172.20 126.69,170.98 126.36,169.98 125.80,169.20 125.02,168.64 124.02,168.31"/>
    </edge>
    <edge id=":v130_165_w1" function="walkingarea">
        <lane id=":v130_165_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="133.20,168.20 133.20,172.20 135.20,172.20 135.20,157.80 133.20,157.80 133.20,161.80"/>
    </edge>
    <edge id=":v130_165_w2" function="walkingarea">
        <lane id=":v130_165_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="126.80,157.80 124.80,157.80 122.80,159.80 122.80,161.80 124.02,161.69 125.02,161.36 125.80,160.80 126.36,160.02 126.69,159.02"/>
    </edge>
    <edge id=":v130_240_0" function="internal">
        <lane id=":v130_240_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="128.40,247.20 128.40,232.80"/>
    </edge>
    <edge id=":v130_240_1" function="internal">
        <lane id=":v130_240_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="128.40,247.20 128.95,243.35 129.04,243.20"/>
    </edge>
    <edge id=":v130_240_6" function="internal">
        <lane id=":v130_240_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="129.04,243.20 130.60,240.60 133.35,238.95 137.20,238.40"/>
    </edge>
    <edge id=":v130_240_2" function="internal">
        <lane id=":v130_240_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="137.20,241.60 134.75,241.95 133.00,243.00 131.95,244.75 131.60,247.20"/>
    </edge>
    <edge id=":v130_240_3" function="internal">
        <lane id=":v130_240_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="137.20,241.60 133.35,241.05 130.60,239.40 128.95,236.65 128.40,232.80"/>
    </edge>
    <edge id=":v130_240_4" function="internal">
        <lane id=":v130_240_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="131.60,232.80 131.95,235.25 133.00,237.00 133.20,237.12"/>
    </edge>
    <edge id=":v130_240_5" function="internal">
        <lane id=":v130_240_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="131.60,232.80 131.60,247.20"/>
    </edge>
    <edge id=":v130_240_7" function="internal">
        <lane id=":v130_240_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="133.20,237.12 134.75,238.05 137.20,238.40"/>
    </edge>
    <edge id=":v130_240_c0" function="crossing" crossingEdges="v130_240_t130 t130_v130_240">
        <lane id=":v130_240_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.20,245.20 126.80,245.20" outlineShape="133.30,247.20 126.70,247.20 126.80,243.20 137.20,243.20 135.98,243.31 134.98,243.64 134.20,244.20 133.64,244.98 133.31,245.98"/>
    </edge>
    <edge id=":v130_240_c1" function="crossing" crossingEdges="v130_240_v270_240 v270_240_v130_240">
        <lane id=":v130_240_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.20,236.80 135.20,243.20" outlineShape="137.20,236.70 137.20,243.30 133.20,247.20 135.20,247.20 137.20,245.20 137.20,243.20 133.20,247.20 133.20,232.80 133.31,234.02 133.64,235.02 134.20,235.80 134.98,236.36 135.98,236.69"/>
    </edge>
    <edge id=":v130_240_c2" function="crossing" crossingEdges="v130_240_v130_165 v130_165_v130_240">
        <lane id=":v130_240_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="126.80,234.80 133.20,234.80" outlineShape="126.70,232.80 133.30,232.80 137.20,236.80 137.20,234.80 135.20,232.80 133.20,232.80 137.20,236.80 126.80,236.80"/>
    </edge>
    <edge id=":v130_240_w0" function="walkingarea">
        <lane id=":v130_240_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="126.80,236.80 126.80,232.80 124.80,232.80 124.80,247.20 126.80,247.20 126.80,243.20"/>
    </edge>
    <edge id=":v130_240_w1" function="walkingarea">
        <lane id=":v130_240_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="133.20,247.20 135.20,247.20 137.20,245.20 137.20,243.20 135.98,243.31 134.98,243.64 134.20,244.20 133.64,244.98 133.31,245.98"/>
    </edge>
    <edge id=":v130_240_w2" function="walkingarea">
        <lane id=":v130_240_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="137.20,236.80 137.20,234.80 135.20,232.80 133.20,232.80 133.31,234.02 133.64,235.02 134.20,235.80 134.98,236.36 135.98,236.69"/>
    </edge>
    <edge id=":v270_110_0" function="internal">
        <lane id=":v270_110_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="268.40,117.20 268.05,114.75 267.00,113.00 266.80,112.88"/>
    </edge>
    <edge id=":v270_110_1" function="internal">
        <lane id=":v270_110_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="268.40,117.20 268.40,102.80"/>
    </edge>
    <edge id=":v270_110_6" function="internal">
        <lane id=":v270_110_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.80,112.88 265.25,111.95 262.80,111.60"/>
    </edge>
    <edge id=":v270_110_2" function="internal">
        <lane id=":v270_110_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="271.60,102.80 271.60,117.20"/>
    </edge>
    <edge id=":v270_110_3" function="internal">
        <lane id=":v270_110_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="271.60,102.80 271.05,106.65 270.96,106.80"/>
    </edge>
    <edge id=":v270_110_7" function="internal">
        <lane id=":v270_110_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="270.96,106.80 269.40,109.40 266.65,111.05 262.80,111.60"/>
    </edge>
    <edge id=":v270_110_4" function="internal">
        <lane id=":v270_110_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="262.80,108.40 265.25,108.05 267.00,107.00 268.05,105.25 268.40,102.80"/>
    </edge>
    <edge id=":v270_110_5" function="internal">
        <lane id=":v270_110_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="262.80,108.40 266.65,108.95 269.40,110.60 271.05,113.35 271.60,117.20"/>
    </edge>
    <edge id=":v270_110_c0" function="crossing" crossingEdges="v270_110_v270_220 v270_220_v270_110">
        <lane id=":v270_110_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,115.20 266.80,115.20" outlineShape="273.20,117.20 266.80,117.20 262.80,113.20 262.80,115.20 264.80,117.20 266.80,117.20 262.80,113.20 273.20,113.20"/>
    </edge>
    <edge id=":v270_110_c1" function="crossing" crossingEdges="v270_110_b270 b270_v270_110">
        <lane id=":v270_110_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,104.80 273.20,104.80" outlineShape="266.80,102.80 273.20,102.80 273.20,106.80 262.80,106.80 264.02,106.69 265.02,106.36 265.80,105.80 266.36,105.02 266.69,104.02"/>
    </edge>
    <edge id=":v270_110_c2" function="crossing" crossingEdges="v270_110_v130_110 v130_110_v270_110">
        <lane id=":v270_110_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,113.20 264.80,106.80" outlineShape="262.80,113.30 262.80,106.70 264.02,106.69 265.02,106.36 265.80,105.80 266.36,105.02 266.47,104.69 266.80,106.80 266.80,113.20 266.47,115.31 266.36,114.98 265.80,114.20 265.02,113.64 264.02,113.31"/>
    </edge>
    <edge id=":v270_110_w0" function="walkingarea">
        <lane id=":v270_110_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,113.20 262.80,115.20 264.80,117.20 266.80,117.20 266.69,115.98 266.36,114.98 265.80,114.20 265.02,113.64 264.02,113.31"/>
    </edge>
    <edge id=":v270_110_w1" function="walkingarea">
        <lane id=":v270_110_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="273.20,113.20 273.20,117.20 275.20,117.20 275.20,102.80 273.20,102.80 273.20,106.80"/>
    </edge>
    <edge id=":v270_110_w2" function="walkingarea">
        <lane id=":v270_110_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,102.80 264.80,102.80 262.80,104.80 262.80,106.80 264.02,106.69 265.02,106.36 265.80,105.80 266.36,105.02 266.69,104.02"/>
    </edge>
    <edge id=":v270_220_0" function="internal">
        <lane id=":v270_220_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="268.40,227.20 268.40,212.80"/>
    </edge>
    <edge id=":v270_220_1" function="internal">
        <lane id=":v270_220_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="268.40,227.20 268.95,223.35 269.04,223.20"/>
    </edge>
    <edge id=":v270_220_6" function="internal">
        <lane id=":v270_220_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="269.04,223.20 270.60,220.60 273.35,218.95 277.20,218.40"/>
    </edge>
    <edge id=":v270_220_2" function="internal">
        <lane id=":v270_220_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="277.20,221.60 274.75,221.95 273.00,223.00 272.88,223.20"/>
    </edge>
    <edge id=":v270_220_3" function="internal">
        <lane id=":v270_220_3_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="277.20,221.60 273.35,221.05 270.60,219.40 269.04,216.80"/>
    </edge>
    <edge id=":v270_220_7" function="internal">
        <lane id=":v270_220_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="272.88,223.20 271.95,224.75 271.60,227.20"/>
    </edge>
    <edge id=":v270_220_8" function="internal">
        <lane id=":v270_220_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="269.04,216.80 268.95,216.65 268.40,212.80"/>
    </edge>
    <edge id=":v270_220_4" function="internal">
        <lane id=":v270_220_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="271.60,212.80 271.95,215.25 273.00,217.00 273.20,217.12"/>
    </edge>
    <edge id=":v270_220_5" function="internal">
        <lane id=":v270_220_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="271.60,212.80 271.60,227.20"/>
    </edge>
    <edge id=":v270_220_9" function="internal">
        <lane id=":v270_220_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="273.20,217.12 274.75,218.05 277.20,218.40"/>
    </edge>
    <edge id=":v270_220_c0" function="crossing" crossingEdges="v270_220_v270_240 v270_240_v270_220">
        <lane id=":v270_220_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,225.20 266.80,225.20" outlineShape="273.20,227.20 266.80,227.20 266.80,223.20 277.20,223.20 275.98,223.31 274.98,223.64 274.20,224.20 273.64,224.98 273.31,225.98"/>
    </edge>
    <edge id=":v270_220_c1" function="crossing" crossingEdges="v270_220_r220 r220_v270_220">
        <lane id=":v270_220_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,216.80 275.20,223.20" outlineShape="277.20,216.70 277.20,223.30 273.20,227.20 275.20,227.20 277.20,225.20 277.20,223.20 273.20,227.20 273.20,212.80 273.31,214.02 273.64,215.02 274.20,215.80 274.98,216.36 275.98,216.69"/>
    </edge>
    <edge id=":v270_220_c2" function="crossing" crossingEdges="v270_220_v270_110 v270_110_v270_220">
        <lane id=":v270_220_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,214.80 273.20,214.80" outlineShape="266.80,212.80 273.20,212.80 277.20,216.80 277.20,214.80 275.20,212.80 273.20,212.80 277.20,216.80 266.80,216.80"/>
    </edge>
    <edge id=":v270_220_w0" function="walkingarea">
        <lane id=":v270_220_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="266.80,216.80 266.80,212.80 264.80,212.80 264.80,227.20 266.80,227.20 266.80,223.20"/>
    </edge>
    <edge id=":v270_220_w1" function="walkingarea">
        <lane id=":v270_220_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="273.20,227.20 275.20,227.20 277.20,225.20 277.20,223.20 275.98,223.31 274.98,223.64 274.20,224.20 273.64,224.98 273.31,225.98"/>
    </edge>
    <edge id=":v270_220_w2" function="walkingarea">
        <lane id=":v270_220_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="277.20,216.80 277.20,214.80 275.20,212.80 273.20,212.80 273.31,214.02 273.64,215.02 274.20,215.80 274.98,216.36 275.98,216.69"/>
    </edge>
    <edge id=":v270_240_0" function="internal">
        <lane id=":v270_240_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="268.40,247.20 268.05,244.75 267.00,243.00 266.80,242.88"/>
    </edge>
    <edge id=":v270_240_1" function="internal">
        <lane id=":v270_240_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="268.40,247.20 268.40,232.80"/>
    </edge>
    <edge id=":v270_240_6" function="internal">
        <lane id=":v270_240_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.80,242.88 265.25,241.95 262.80,241.60"/>
    </edge>
    <edge id=":v270_240_2" function="internal">
        <lane id=":v270_240_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="271.60,232.80 271.60,247.20"/>
    </edge>
    <edge id=":v270_240_3" function="internal">
        <lane id=":v270_240_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="271.60,232.80 271.05,236.65 270.96,236.80"/>
    </edge>
    <edge id=":v270_240_7" function="internal">
        <lane id=":v270_240_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="270.96,236.80 269.40,239.40 266.65,241.05 262.80,241.60"/>
    </edge>
    <edge id=":v270_240_4" function="internal">
        <lane id=":v270_240_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="262.80,238.40 265.25,238.05 267.00,237.00 268.05,235.25 268.40,232.80"/>
    </edge>
    <edge id=":v270_240_5" function="internal">
        <lane id=":v270_240_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="262.80,238.40 266.65,238.95 269.40,240.60 271.05,243.35 271.60,247.20"/>
    </edge>
    <edge id=":v270_240_c0" function="crossing" crossingEdges="v270_240_t270 t270_v270_240">
        <lane id=":v270_240_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,245.20 266.80,245.20" outlineShape="273.20,247.20 266.80,247.20 262.80,243.20 262.80,245.20 264.80,247.20 266.80,247.20 262.80,243.20 273.20,243.20"/>
    </edge>
    <edge id=":v270_240_c1" function="crossing" crossingEdges="v270_240_v270_220 v270_220_v270_240">
        <lane id=":v270_240_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,234.80 273.20,234.80" outlineShape="266.80,232.80 273.20,232.80 273.20,236.80 262.80,236.80 264.02,236.69 265.02,236.36 265.80,235.80 266.36,235.02 266.69,234.02"/>
    </edge>
    <edge id=":v270_240_c2" function="crossing" crossingEdges="v270_240_v130_240 v130_240_v270_240">
        <lane id=":v270_240_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,243.20 264.80,236.80" outlineShape="262.80,243.30 262.80,236.70 266.80,232.80 264.80,232.80 262.80,234.80 262.80,236.80 266.80,232.80 266.80,247.20 266.69,245.98 266.36,244.98 265.80,244.20 265.02,243.64 264.02,243.31"/>
    </edge>
    <edge id=":v270_240_w0" function="walkingarea">
        <lane id=":v270_240_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,243.20 262.80,245.20 264.80,247.20 266.80,247.20 266.69,245.98 266.36,244.98 265.80,244.20 265.02,243.64 264.02,243.31"/>
    </edge>
    <edge id=":v270_240_w1" function="walkingarea">
        <lane id=":v270_240_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="273.20,243.20 273.20,247.20 275.20,247.20 275.20,232.80 273.20,232.80 273.20,236.80"/>
    </edge>
    <edge id=":v270_240_w2" function="walkingarea">
        <lane id=":v270_240_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,232.80 264.80,232.80 262.80,234.80 262.80,236.80 264.02,236.69 265.02,236.36 265.80,235.80 266.36,235.02 266.69,234.02"/>
    </edge>

    <edge id="b130_b270" from="b130" to="b270" priority="2">
        <lane id="b130_b270_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="137.20,-4.20 262.80,-4.20"/>
        <lane id="b130_b270_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="137.20,-1.60 262.80,-1.60"/>
    </edge>
    <edge id="b130_c00" from="b130" to="c00" priority="2">
        <lane id="b130_c00_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="122.80,4.20 5.20,4.20"/>
        <lane id="b130_c00_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="122.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="b130_v130_110" from="b130" to="v130_110" priority="2">
        <lane id="b130_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="95.60" width="2.00" shape="134.20,7.20 134.20,102.80"/>
        <lane id="b130_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="95.60" width="3.20" shape="131.60,7.20 131.60,102.80"/>
    </edge>
    <edge id="b270_b130" from="b270" to="b130" priority="2">
        <lane id="b270_b130_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="262.80,4.20 137.20,4.20"/>
        <lane id="b270_b130_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="262.80,1.60 137.20,1.60"/>
    </edge>
    <edge id="b270_c10" from="b270" to="c10" priority="2">
        <lane id="b270_c10_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="277.20,-4.20 394.80,-4.20"/>
        <lane id="b270_c10_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="277.20,-1.60 394.80,-1.60"/>
    </edge>
    <edge id="b270_v270_110" from="b270" to="v270_110" priority="2">
        <lane id="b270_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="95.60" width="2.00" shape="274.20,7.20 274.20,102.80"/>
        <lane id="b270_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="95.60" width="3.20" shape="271.60,7.20 271.60,102.80"/>
    </edge>
    <edge id="c00_b130" from="c00" to="b130" priority="2">
        <lane id="c00_b130_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="5.20,-4.20 122.80,-4.20"/>
        <lane id="c00_b130_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="5.20,-1.60 122.80,-1.60"/>
    </edge>
    <edge id="c00_l165" from="c00" to="l165" priority="2">
        <lane id="c00_l165_0" index="0" allow="pedestrian" speed="8.33" length="152.60" width="2.00" shape="4.20,5.20 4.20,157.80"/>
        <lane id="c00_l165_1" index="1" disallow="pedestrian" speed="8.33" length="152.60" width="3.20" shape="1.60,5.20 1.60,157.80"/>
    </edge>
    <edge id="c01_l165" from="c01" to="l165" priority="2">
        <lane id="c01_l165_0" index="0" allow="pedestrian" speed="8.33" length="152.60" width="2.00" shape="-4.20,324.80 -4.20,172.20"/>
        <lane id="c01_l165_1" index="1" disallow="pedestrian" speed="8.33" length="152.60" width="3.20" shape="-1.60,324.80 -1.60,172.20"/>
    </edge>
    <edge id="c01_t130" from="c01" to="t130" priority="2">
        <lane id="c01_t130_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="5.20,325.80 122.80,325.80"/>
        <lane id="c01_t130_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="5.20,328.40 122.80,328.40"/>
    </edge>
    <edge id="c10_b270" from="c10" to="b270" priority="2">
        <lane id="c10_b270_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="394.80,4.20 277.20,4.20"/>
        <lane id="c10_b270_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="394.80,1.60 277.20,1.60"/>
    </edge>
    <edge id="c10_r220" from="c10" to="r220" priority="2">
        <lane id="c10_r220_0" index="0" allow="pedestrian" speed="8.33" length="207.60" width="2.00" shape="404.20,5.20 404.20,212.80"/>
        <lane id="c10_r220_1" index="1" disallow="pedestrian" speed="8.33" length="207.60" width="3.20" shape="401.60,5.20 401.60,212.80"/>
    </edge>
    <edge id="c11_r220" from="c11" to="r220" priority="2">
        <lane id="c11_r220_0" index="0" allow="pedestrian" speed="8.33" length="97.60" width="2.00" shape="395.80,324.80 395.80,227.20"/>
        <lane id="c11_r220_1" index="1" disallow="pedestrian" speed="8.33" length="97.60" width="3.20" shape="398.40,324.80 398.40,227.20"/>
    </edge>
    <edge id="c11_t270" from="c11" to="t270" priority="2">
        <lane id="c11_t270_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="394.80,334.20 277.20,334.20"/>
        <lane id="c11_t270_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="394.80,331.60 277.20,331.60"/>
    </edge>
    <edge id="l165_c00" from="l165" to="c00" priority="2">
        <lane id="l165_c00_0" index="0" allow="pedestrian" speed="8.33" length="152.60" width="2.00" shape="-4.20,157.80 -4.20,5.20"/>
        <lane id="l165_c00_1" index="1" disallow="pedestrian" speed="8.33" length="152.60" width="3.20" shape="-1.60,157.80 -1.60,5.20"/>
    </edge>
    <edge id="l165_c01" from="l165" to="c01" priority="2">
        <lane id="l165_c01_0" index="0" allow="pedestrian" speed="8.33" length="152.60" width="2.00" shape="4.20,172.20 4.20,324.80"/>
        <lane id="l165_c01_1" index="1" disallow="pedestrian" speed="8.33" length="152.60" width="3.20" shape="1.60,172.20 1.60,324.80"/>
    </edge>
    <edge id="l165_v130_165" from="l165" to="v130_165" priority="1">
        <lane id="l165_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="7.20,160.80 122.80,160.80"/>
        <lane id="l165_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="7.20,163.40 122.80,163.40"/>
    </edge>
    <edge id="r220_c10" from="r220" to="c10" priority="2">
        <lane id="r220_c10_0" index="0" allow="pedestrian" speed="8.33" length="207.60" width="2.00" shape="395.80,212.80 395.80,5.20"/>
        <lane id="r220_c10_1" index="1" disallow="pedestrian" speed="8.33" length="207.60" width="3.20" shape="398.40,212.80 398.40,5.20"/>
    </edge>
    <edge id="r220_c11" from="r220" to="c11" priority="2">
        <lane id="r220_c11_0" index="0" allow="pedestrian" speed="8.33" length="97.60" width="2.00" shape="404.20,227.20 404.20,324.80"/>
        <lane id="r220_c11_1" index="1" disallow="pedestrian" speed="8.33" length="97.60" width="3.20" shape="401.60,227.20 401.60,324.80"/>
    </edge>
    <edge id="r220_v270_220" from="r220" to="v270_220" priority="1">
        <lane id="r220_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="392.80,224.20 277.20,224.20"/>
        <lane id="r220_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="392.80,221.60 277.20,221.60"/>
    </edge>
    <edge id="t130_c01" from="t130" to="c01" priority="2">
        <lane id="t130_c01_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="122.80,334.20 5.20,334.20"/>
        <lane id="t130_c01_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="122.80,331.60 5.20,331.60"/>
    </edge>
    <edge id="t130_t270" from="t130" to="t270" priority="2">
        <lane id="t130_t270_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="137.20,325.80 262.80,325.80"/>
        <lane id="t130_t270_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="137.20,328.40 262.80,328.40"/>
    </edge>
    <edge id="t130_v130_240" from="t130" to="v130_240" priority="2">
        <lane id="t130_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="75.60" width="2.00" shape="125.80,322.80 125.80,247.20"/>
        <lane id="t130_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="75.60" width="3.20" shape="128.40,322.80 128.40,247.20"/>
    </edge>
    <edge id="t270_c11" from="t270" to="c11" priority="2">
        <lane id="t270_c11_0" index="0" allow="pedestrian" speed="8.33" length="117.60" width="2.00" shape="277.20,325.80 394.80,325.80"/>
        <lane id="t270_c11_1" index="1" disallow="pedestrian" speed="8.33" length="117.60" width="3.20" shape="277.20,328.40 394.80,328.40"/>
    </edge>
    <edge id="t270_t130" from="t270" to="t130" priority="2">
        <lane id="t270_t130_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="262.80,334.20 137.20,334.20"/>
        <lane id="t270_t130_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="262.80,331.60 137.20,331.60"/>
    </edge>
    <edge id="t270_v270_240" from="t270" to="v270_240" priority="2">
        <lane id="t270_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="75.60" width="2.00" shape="265.80,322.80 265.80,247.20"/>
        <lane id="t270_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="75.60" width="3.20" shape="268.40,322.80 268.40,247.20"/>
    </edge>
    <edge id="v130_110_b130" from="v130_110" to="b130" priority="2">
        <lane id="v130_110_b130_0" index="0" allow="pedestrian" speed="8.33" length="95.60" width="2.00" shape="125.80,102.80 125.80,7.20"/>
        <lane id="v130_110_b130_1" index="1" disallow="pedestrian" speed="8.33" length="95.60" width="3.20" shape="128.40,102.80 128.40,7.20"/>
    </edge>
    <edge id="v130_110_v130_165" from="v130_110" to="v130_165" priority="2">
        <lane id="v130_110_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="40.60" width="2.00" shape="134.20,117.20 134.20,157.80"/>
        <lane id="v130_110_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="40.60" width="3.20" shape="131.60,117.20 131.60,157.80"/>
    </edge>
    <edge id="v130_110_v270_110" from="v130_110" to="v270_110" priority="1">
        <lane id="v130_110_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="137.20,105.80 262.80,105.80"/>
        <lane id="v130_110_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="137.20,108.40 262.80,108.40"/>
    </edge>
    <edge id="v130_165_l165" from="v130_165" to="l165" priority="1">
        <lane id="v130_165_l165_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="122.80,169.20 7.20,169.20"/>
        <lane id="v130_165_l165_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="122.80,166.60 7.20,166.60"/>
    </edge>
    <edge id="v130_165_v130_110" from="v130_165" to="v130_110" priority="2">
        <lane id="v130_165_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="40.60" width="2.00" shape="125.80,157.80 125.80,117.20"/>
        <lane id="v130_165_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="40.60" width="3.20" shape="128.40,157.80 128.40,117.20"/>
    </edge>
    <edge id="v130_165_v130_240" from="v130_165" to="v130_240" priority="2">
        <lane id="v130_165_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="60.60" width="2.00" shape="134.20,172.20 134.20,232.80"/>
        <lane id="v130_165_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="60.60" width="3.20" shape="131.60,172.20 131.60,232.80"/>
    </edge>
    <edge id="v130_240_t130" from="v130_240" to="t130" priority="2">
        <lane id="v130_240_t130_0" index="0" allow="pedestrian" speed="8.33" length="75.60" width="2.00" shape="134.20,247.20 134.20,322.80"/>
        <lane id="v130_240_t130_1" index="1" disallow="pedestrian" speed="8.33" length="75.60" width="3.20" shape="131.60,247.20 131.60,322.80"/>
    </edge>
    <edge id="v130_240_v130_165" from="v130_240" to="v130_165" priority="2">
        <lane id="v130_240_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="60.60" width="2.00" shape="125.80,232.80 125.80,172.20"/>
        <lane id="v130_240_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="60.60" width="3.20" shape="128.40,232.80 128.40,172.20"/>
    </edge>
    <edge id="v130_240_v270_240" from="v130_240" to="v270_240" priority="1">
        <lane id="v130_240_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="137.20,235.80 262.80,235.80"/>
        <lane id="v130_240_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="137.20,238.40 262.80,238.40"/>
    </edge>
    <edge id="v270_110_b270" from="v270_110" to="b270" priority="2">
        <lane id="v270_110_b270_0" index="0" allow="pedestrian" speed="8.33" length="95.60" width="2.00" shape="265.80,102.80 265.80,7.20"/>
        <lane id="v270_110_b270_1" index="1" disallow="pedestrian" speed="8.33" length="95.60" width="3.20" shape="268.40,102.80 268.40,7.20"/>
    </edge>
    <edge id="v270_110_v130_110" from="v270_110" to="v130_110" priority="1">
        <lane id="v270_110_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="262.80,114.20 137.20,114.20"/>
        <lane id="v270_110_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="262.80,111.60 137.20,111.60"/>
    </edge>
    <edge id="v270_110_v270_220" from="v270_110" to="v270_220" priority="2">
        <lane id="v270_110_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="95.60" width="2.00" shape="274.20,117.20 274.20,212.80"/>
        <lane id="v270_110_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="95.60" width="3.20" shape="271.60,117.20 271.60,212.80"/>
    </edge>
    <edge id="v270_220_r220" from="v270_220" to="r220" priority="1">
        <lane id="v270_220_r220_0" index="0" allow="pedestrian" speed="8.33" length="115.60" width="2.00" shape="277.20,215.80 392.80,215.80"/>
        <lane id="v270_220_r220_1" index="1" disallow="pedestrian" speed="8.33" length="115.60" width="3.20" shape="277.20,218.40 392.80,218.40"/>
    </edge>
    <edge id="v270_220_v270_110" from="v270_220" to="v270_110" priority="2">
        <lane id="v270_220_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="95.60" width="2.00" shape="265.80,212.80 265.80,117.20"/>
        <lane id="v270_220_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="95.60" width="3.20" shape="268.40,212.80 268.40,117.20"/>
    </edge>
    <edge id="v270_220_v270_240" from="v270_220" to="v270_240" priority="2">
        <lane id="v270_220_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="5.60" width="2.00" shape="274.20,227.20 274.20,232.80"/>
        <lane id="v270_220_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="5.60" width="3.20" shape="271.60,227.20 271.60,232.80"/>
    </edge>
    <edge id="v270_240_t270" from="v270_240" to="t270" priority="2">
        <lane id="v270_240_t270_0" index="0" allow="pedestrian" speed="8.33" length="75.60" width="2.00" shape="274.20,247.20 274.20,322.80"/>
        <lane id="v270_240_t270_1" index="1" disallow="pedestrian" speed="8.33" length="75.60" width="3.20" shape="271.60,247.20 271.60,322.80"/>
    </edge>
    <edge id="v270_240_v130_240" from="v270_240" to="v130_240" priority="1">
        <lane id="v270_240_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="125.60" width="2.00" shape="262.80,244.20 137.20,244.20"/>
        <lane id="v270_240_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="125.60" width="3.20" shape="262.80,241.60 137.20,241.60"/>
    </edge>
    <edge id="v270_240_v270_220" from="v270_240" to="v270_220" priority="2">
        <lane id="v270_240_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="5.60" width="2.00" shape="265.80,232.80 265.80,227.20"/>
        <lane id="v270_240_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="5.60" width="3.20" shape="268.40,232.80 268.40,227.20"/>
    </edge>

    <tlLogic id="v130_165" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="v270_220" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>

    <junction id="b130" type="priority" x="130.00" y="0.00" incLanes="v130_110_b130_0 v130_110_b130_1 b270_b130_0 b270_b130_1 c00_b130_0 c00_b130_1 :b130_w1_0 :b130_w2_0 :b130_w0_0" intLanes=":b130_0_0 :b130_1_0 :b130_6_0 :b130_3_0 :b130_4_0 :b130_7_0 :b130_c0_0 :b130_c1_0 :b130_c2_0" shape="124.80,7.20 135.20,7.20 135.42,6.09 135.70,5.70 136.09,5.42 136.59,5.26 137.20,5.20 137.20,-5.20 122.80,-5.20 122.80,5.20 123.91,5.42 124.30,5.70 124.58,6.09 124.74,6.59">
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
    <junction id="b270" type="priority" x="270.00" y="0.00" incLanes="v270_110_b270_0 v270_110_b270_1 c10_b270_0 c10_b270_1 b130_b270_0 b130_b270_1 :b270_w1_0 :b270_w2_0 :b270_w0_0" intLanes=":b270_0_0 :b270_1_0 :b270_6_0 :b270_3_0 :b270_4_0 :b270_7_0 :b270_c0_0 :b270_c1_0 :b270_c2_0" shape="264.80,7.20 275.20,7.20 275.42,6.09 275.70,5.70 276.09,5.42 276.59,5.26 277.20,5.20 277.20,-5.20 262.80,-5.20 262.80,5.20 263.91,5.42 264.30,5.70 264.58,6.09 264.74,6.59">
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
    <junction id="c00" type="priority" x="0.00" y="0.00" incLanes="l165_c00_0 l165_c00_1 b130_c00_0 b130_c00_1 :c00_w1_0" intLanes=":c00_0_0 :c00_1_0 :c00_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c01" type="priority" x="0.00" y="330.00" incLanes="t130_c01_0 t130_c01_1 l165_c01_0 l165_c01_1 :c01_w1_0" intLanes=":c01_0_0 :c01_1_0 :c01_c0_0" shape="5.20,335.20 5.20,324.80 -5.20,324.80 -4.91,327.98 -4.04,330.58 -2.60,332.60 -0.58,334.04 2.02,334.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c10" type="priority" x="400.00" y="0.00" incLanes="r220_c10_0 r220_c10_1 b270_c10_0 b270_c10_1 :c10_w1_0" intLanes=":c10_0_0 :c10_1_0 :c10_c0_0" shape="394.80,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c11" type="priority" x="400.00" y="330.00" incLanes="r220_c11_0 r220_c11_1 t270_c11_0 t270_c11_1 :c11_w1_0" intLanes=":c11_0_0 :c11_1_0 :c11_c0_0" shape="405.20,324.80 394.80,324.80 394.80,335.20 397.98,334.91 400.58,334.04 402.60,332.60 404.04,330.58 404.91,327.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="l165" type="priority" x="0.00" y="165.00" incLanes="c01_l165_0 c01_l165_1 v130_165_l165_0 v130_165_l165_1 c00_l165_0 c00_l165_1 :l165_w1_0 :l165_w2_0 :l165_w0_0" intLanes=":l165_0_0 :l165_6_0 :l165_2_0 :l165_3_0 :l165_7_0 :l165_5_0 :l165_c0_0 :l165_c1_0 :l165_c2_0" shape="-5.20,172.20 5.20,172.20 5.42,171.09 5.70,170.70 6.09,170.42 6.59,170.26 7.20,170.20 7.20,159.80 6.09,159.58 5.70,159.30 5.42,158.91 5.26,158.41 5.20,157.80 -5.20,157.80">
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
    <junction id="r220" type="priority" x="400.00" y="220.00" incLanes="c11_r220_0 c11_r220_1 c10_r220_0 c10_r220_1 v270_220_r220_0 v270_220_r220_1 :r220_w1_0 :r220_w2_0 :r220_w0_0" intLanes=":r220_6_0 :r220_1_0 :r220_2_0 :r220_7_0 :r220_4_0 :r220_5_0 :r220_c0_0 :r220_c1_0 :r220_c2_0" shape="394.80,227.20 405.20,227.20 405.20,212.80 394.80,212.80 394.58,213.91 394.30,214.30 393.91,214.58 393.41,214.74 392.80,214.80 392.80,225.20 393.91,225.42 394.30,225.70 394.58,226.09 394.74,226.59">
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
    <junction id="t130" type="priority" x="130.00" y="330.00" incLanes="t270_t130_0 t270_t130_1 v130_240_t130_0 v130_240_t130_1 c01_t130_0 c01_t130_1 :t130_w1_0 :t130_w2_0 :t130_w0_0" intLanes=":t130_0_0 :t130_6_0 :t130_2_0 :t130_3_0 :t130_7_0 :t130_5_0 :t130_c0_0 :t130_c1_0 :t130_c2_0" shape="137.20,335.20 137.20,324.80 136.09,324.58 135.70,324.30 135.42,323.91 135.26,323.41 135.20,322.80 124.80,322.80 124.58,323.91 124.30,324.30 123.91,324.58 123.41,324.74 122.80,324.80 122.80,335.20">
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
    <junction id="t270" type="priority" x="270.00" y="330.00" incLanes="c11_t270_0 c11_t270_1 v270_240_t270_0 v270_240_t270_1 t130_t270_0 t130_t270_1 :t270_w1_0 :t270_w2_0 :t270_w0_0" intLanes=":t270_0_0 :t270_6_0 :t270_2_0 :t270_3_0 :t270_7_0 :t270_5_0 :t270_c0_0 :t270_c1_0 :t270_c2_0" shape="277.20,335.20 277.20,324.80 276.09,324.58 275.70,324.30 275.42,323.91 275.26,323.41 275.20,322.80 264.80,322.80 264.58,323.91 264.30,324.30 263.91,324.58 263.41,324.74 262.80,324.80 262.80,335.20">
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
    <junction id="v130_110" type="priority" x="130.00" y="110.00" incLanes="v130_165_v130_110_0 v130_165_v130_110_1 v270_110_v130_110_0 v270_110_v130_110_1 b130_v130_110_0 b130_v130_110_1 :v130_110_w1_0 :v130_110_w2_0 :v130_110_w0_0" intLanes=":v130_110_0_0 :v130_110_6_0 :v130_110_2_0 :v130_110_3_0 :v130_110_7_0 :v130_110_5_0 :v130_110_c0_0 :v130_110_c1_0 :v130_110_c2_0" shape="124.80,117.20 135.20,117.20 135.42,116.09 135.70,115.70 136.09,115.42 136.59,115.26 137.20,115.20 137.20,104.80 136.09,104.58 135.70,104.30 135.42,103.91 135.26,103.41 135.20,102.80 124.80,102.80">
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
    <junction id="v130_165" type="traffic_light" x="130.00" y="165.00" incLanes="v130_240_v130_165_0 v130_240_v130_165_1 v130_110_v130_165_0 v130_110_v130_165_1 l165_v130_165_0 l165_v130_165_1 :v130_165_w1_0 :v130_165_w2_0 :v130_165_w0_0" intLanes=":v130_165_6_0 :v130_165_1_0 :v130_165_2_0 :v130_165_7_0 :v130_165_8_0 :v130_165_9_0 :v130_165_c0_0 :v130_165_c1_0 :v130_165_c2_0" shape="124.80,172.20 135.20,172.20 135.20,157.80 124.80,157.80 124.58,158.91 124.30,159.30 123.91,159.58 123.41,159.74 122.80,159.80 122.80,170.20 123.91,170.42 124.30,170.70 124.58,171.09 124.74,171.59">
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
    <junction id="v130_240" type="priority" x="130.00" y="240.00" incLanes="t130_v130_240_0 t130_v130_240_1 v270_240_v130_240_0 v270_240_v130_240_1 v130_165_v130_240_0 v130_165_v130_240_1 :v130_240_w1_0 :v130_240_w2_0 :v130_240_w0_0" intLanes=":v130_240_0_0 :v130_240_6_0 :v130_240_2_0 :v130_240_3_0 :v130_240_7_0 :v130_240_5_0 :v130_240_c0_0 :v130_240_c1_0 :v130_240_c2_0" shape="124.80,247.20 135.20,247.20 135.42,246.09 135.70,245.70 136.09,245.42 136.59,245.26 137.20,245.20 137.20,234.80 136.09,234.58 135.70,234.30 135.42,233.91 135.26,233.41 135.20,232.80 124.80,232.80">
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
    <junction id="v270_110" type="priority" x="270.00" y="110.00" incLanes="v270_220_v270_110_0 v270_220_v270_110_1 b270_v270_110_0 b270_v270_110_1 v130_110_v270_110_0 v130_110_v270_110_1 :v270_110_w1_0 :v270_110_w2_0 :v270_110_w0_0" intLanes=":v270_110_6_0 :v270_110_1_0 :v270_110_2_0 :v270_110_7_0 :v270_110_4_0 :v270_110_5_0 :v270_110_c0_0 :v270_110_c1_0 :v270_110_c2_0" shape="264.80,117.20 275.20,117.20 275.20,102.80 264.80,102.80 264.58,103.91 264.30,104.30 263.91,104.58 263.41,104.74 262.80,104.80 262.80,115.20 263.91,115.42 264.30,115.70 264.58,116.09 264.74,116.59">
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
    <junction id="v270_220" type="traffic_light" x="270.00" y="220.00" incLanes="v270_240_v270_220_0 v270_240_v270_220_1 r220_v270_220_0 r220_v270_220_1 v270_110_v270_220_0 v270_110_v270_220_1 :v270_220_w1_0 :v270_220_w2_0 :v270_220_w0_0" intLanes=":v270_220_0_0 :v270_220_6_0 :v270_220_7_0 :v270_220_8_0 :v270_220_9_0 :v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0 :v270_220_c2_0" shape="264.80,227.20 275.20,227.20 275.42,226.09 275.70,225.70 276.09,225.42 276.59,225.26 277.20,225.20 277.20,214.80 276.09,214.58 275.70,214.30 275.42,213.91 275.26,213.41 275.20,212.80 264.80,212.80">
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
    <junction id="v270_240" type="priority" x="270.00" y="240.00" incLanes="t270_v270_240_0 t270_v270_240_1 v270_220_v270_240_0 v270_220_v270_240_1 v130_240_v270_240_0 v130_240_v270_240_1 :v270_240_w1_0 :v270_240_w2_0 :v270_240_w0_0" intLanes=":v270_240_6_0 :v270_240_1_0 :v270_240_2_0 :v270_240_7_0 :v270_240_4_0 :v270_240_5_0 :v270_240_c0_0 :v270_240_c1_0 :v270_240_c2_0" shape="264.80,247.20 275.20,247.20 275.20,232.80 264.80,232.80 264.58,233.91 264.30,234.30 263.91,234.58 263.41,234.74 262.80,234.80 262.80,245.20 263.91,245.42 264.30,245.70 264.58,246.09 264.74,246.59">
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

    <junction id=":b130_6_0" type="internal" x="132.88" y="3.20" incLanes=":b130_2_0" intLanes=":b130_5_0 :b130_c0_0 :b130_c1_0"/>
    <junction id=":b130_7_0" type="internal" x="126.80" y="-0.96" incLanes=":b130_5_0 b270_b130_1" intLanes=":b130_1_0 :b130_2_0 :b130_3_0 :b130_c0_0 :b130_c2_0"/>
    <junction id=":b270_6_0" type="internal" x="272.88" y="3.20" incLanes=":b270_2_0" intLanes=":b270_5_0 :b270_c0_0 :b270_c1_0"/>
    <junction id=":b270_7_0" type="internal" x="266.80" y="-0.96" incLanes=":b270_5_0 c10_b270_1" intLanes=":b270_1_0 :b270_2_0 :b270_3_0 :b270_c0_0 :b270_c2_0"/>
    <junction id=":l165_6_0" type="internal" x="-0.96" y="168.20" incLanes=":l165_1_0 c00_l165_1" intLanes=":l165_3_0 :l165_4_0 :l165_5_0 :l165_c0_0 :l165_c1_0"/>
    <junction id=":l165_7_0" type="internal" x="3.20" y="162.12" incLanes=":l165_4_0" intLanes=":l165_1_0 :l165_c1_0 :l165_c2_0"/>
    <junction id=":r220_6_0" type="internal" x="396.80" y="222.88" incLanes=":r220_0_0" intLanes=":r220_3_0 :r220_c0_0 :r220_c2_0"/>
    <junction id=":r220_7_0" type="internal" x="400.96" y="216.80" incLanes=":r220_3_0 c11_r220_1" intLanes=":r220_0_0 :r220_1_0 :r220_5_0 :r220_c1_0 :r220_c2_0"/>
    <junction id=":t130_6_0" type="internal" x="133.20" y="330.96" incLanes=":t130_1_0 c01_t130_1" intLanes=":t130_3_0 :t130_4_0 :t130_5_0 :t130_c0_0 :t130_c1_0"/>
    <junction id=":t130_7_0" type="internal" x="127.12" y="326.80" incLanes=":t130_4_0" intLanes=":t130_1_0 :t130_c1_0 :t130_c2_0"/>
    <junction id=":t270_6_0" type="internal" x="273.20" y="330.96" incLanes=":t270_1_0 t130_t270_1" intLanes=":t270_3_0 :t270_4_0 :t270_5_0 :t270_c0_0 :t270_c1_0"/>
    <junction id=":t270_7_0" type="internal" x="267.12" y="326.80" incLanes=":t270_4_0" intLanes=":t270_1_0 :t270_c1_0 :t270_c2_0"/>
    <junction id=":v130_110_6_0" type="internal" x="129.04" y="113.20" incLanes=":v130_110_1_0 b130_v130_110_1" intLanes=":v130_110_3_0 :v130_110_4_0 :v130_110_5_0 :v130_110_c0_0 :v130_110_c1_0"/>
    <junction id=":v130_110_7_0" type="internal" x="133.20" y="107.12" incLanes=":v130_110_4_0" intLanes=":v130_110_1_0 :v130_110_c1_0 :v130_110_c2_0"/>
    <junction id=":v130_165_6_0" type="internal" x="126.80" y="167.88" incLanes=":v130_165_0_0" intLanes=":v130_165_3_0 :v130_165_c0_0 :v130_165_c2_0"/>
    <junction id=":v130_165_7_0" type="internal" x="130.96" y="161.80" incLanes=":v130_165_3_0 v130_240_v130_165_1" intLanes=":v130_165_0_0 :v130_165_1_0 :v130_165_5_0 :v130_165_c1_0 :v130_165_c2_0"/>
    <junction id=":v130_165_8_0" type="internal" x="127.12" y="161.80" incLanes=":v130_165_4_0" intLanes=":v130_165_1_0 :v130_165_c1_0 :v130_165_c2_0"/>
    <junction id=":v130_165_9_0" type="internal" x="130.96" y="168.20" incLanes=":v130_165_5_0" intLanes=":v130_165_1_0 :v130_165_2_0 :v130_165_3_0 :v130_165_c0_0 :v130_165_c2_0"/>
    <junction id=":v130_240_6_0" type="internal" x="129.04" y="243.20" incLanes=":v130_240_1_0 v130_165_v130_240_1" intLanes=":v130_240_3_0 :v130_240_4_0 :v130_240_5_0 :v130_240_c0_0 :v130_240_c1_0"/>
    <junction id=":v130_240_7_0" type="internal" x="133.20" y="237.12" incLanes=":v130_240_4_0" intLanes=":v130_240_1_0 :v130_240_c1_0 :v130_240_c2_0"/>
    <junction id=":v270_110_6_0" type="internal" x="266.80" y="112.88" incLanes=":v270_110_0_0" intLanes=":v270_110_3_0 :v270_110_c0_0 :v270_110_c2_0"/>
    <junction id=":v270_110_7_0" type="internal" x="270.96" y="106.80" incLanes=":v270_110_3_0 v270_220_v270_110_1" intLanes=":v270_110_0_0 :v270_110_1_0 :v270_110_5_0 :v270_110_c1_0 :v270_110_c2_0"/>
    <junction id=":v270_220_6_0" type="internal" x="269.04" y="223.20" incLanes=":v270_220_1_0 v270_110_v270_220_1" intLanes=":v270_220_3_0 :v270_220_4_0 :v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0"/>
    <junction id=":v270_220_7_0" type="internal" x="272.88" y="223.20" incLanes=":v270_220_2_0" intLanes=":v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0"/>
    <junction id=":v270_220_8_0" type="internal" x="269.04" y="216.80" incLanes=":v270_220_3_0" intLanes=":v270_220_0_0 :v270_220_1_0 :v270_220_5_0 :v270_220_c1_0 :v270_220_c2_0"/>
    <junction id=":v270_220_9_0" type="internal" x="273.20" y="217.12" incLanes=":v270_220_4_0" intLanes=":v270_220_1_0 :v270_220_c1_0 :v270_220_c2_0"/>
    <junction id=":v270_240_6_0" type="internal" x="266.80" y="242.88" incLanes=":v270_240_0_0" intLanes=":v270_240_3_0 :v270_240_c0_0 :v270_240_c2_0"/>
    <junction id=":v270_240_7_0" type="internal" x="270.96" y="236.80" incLanes=":v270_240_3_0 t270_v270_240_1" intLanes=":v270_240_0_0 :v270_240_1_0 :v270_240_5_0 :v270_240_c1_0 :v270_240_c2_0"/>

    <connection from="b130_b270" to="b270_c10" fromLane="1" toLane="1" via=":b270_4_0" dir="s" state="M"/>
    <connection from="b130_b270" to="b270_v270_110" fromLane="1" toLane="1" via=":b270_5_0" dir="l" state="m"/>
    <connection from="b130_c00" to="c00_l165" fromLane="1" toLane="1" via=":c00_1_0" dir="r" state="m"/>
    <connection from="b130_v130_110" to="v130_110_v270_110" fromLane="1" toLane="1" via=":v130_110_4_0" dir="r" state="m"/>
    <connection from="b130_v130_110" to="v130_110_v130_165" fromLane="1" toLane="1" via=":v130_110_5_0" dir="s" state="M"/>
    <connection from="b270_b130" to="b130_v130_110" fromLane="1" toLane="1" via=":b130_2_0" dir="r" state="m"/>
    <connection from="b270_b130" to="b130_c00" fromLane="1" toLane="1" via=":b130_3_0" dir="s" state="M"/>
    <connection from="b270_c10" to="c10_r220" fromLane="1" toLane="1" via=":c10_1_0" dir="l" state="m"/>
    <connection from="b270_v270_110" to="v270_110_v270_220" fromLane="1" toLane="1" via=":v270_110_2_0" dir="s" state="M"/>
    <connection from="b270_v270_110" to="v270_110_v130_110" fromLane="1" toLane="1" via=":v270_110_3_0" dir="l" state="m"/>
    <connection from="c00_b130" to="b130_b270" fromLane="1" toLane="1" via=":b130_4_0" dir="s" state="M"/>
    <connection from="c00_b130" to="b130_v130_110" fromLane="1" toLane="1" via=":b130_5_0" dir="l" state="m"/>
    <connection from="c00_l165" to="l165_v130_165" fromLane="1" toLane="1" via=":l165_4_0" dir="r" state="m"/>
    <connection from="c00_l165" to="l165_c01" fromLane="1" toLane="1" via=":l165_5_0" dir="s" state="M"/>
    <connection from="c01_l165" to="l165_c00" fromLane="1" toLane="1" via=":l165_0_0" dir="s" state="M"/>
    <connection from="c01_l165" to="l165_v130_165" fromLane="1" toLane="1" via=":l165_1_0" dir="l" state="m"/>
    <connection from="c01_t130" to="t130_v130_240" fromLane="1" toLane="1" via=":t130_4_0" dir="r" state="m"/>
    <connection from="c01_t130" to="t130_t270" fromLane="1" toLane="1" via=":t130_5_0" dir="s" state="M"/>
    <connection from="c10_b270" to="b270_v270_110" fromLane="1" toLane="1" via=":b270_2_0" dir="r" state="m"/>
    <connection from="c10_b270" to="b270_b130" fromLane="1" toLane="1" via=":b270_3_0" dir="s" state="M"/>
    <connection from="c10_r220" to="r220_c11" fromLane="1" toLane="1" via=":r220_2_0" dir="s" state="M"/>
    <connection from="c10_r220" to="r220_v270_220" fromLane="1" toLane="1" via=":r220_3_0" dir="l" state="m"/>
    <connection from="c11_r220" to="r220_v270_220" fromLane="1" toLane="1" via=":r220_0_0" dir="r" state="m"/>
    <connection from="c11_r220" to="r220_c10" fromLane="1" toLane="1" via=":r220_1_0" dir="s" state="M"/>
    <connection from="c11_t270" to="t270_t130" fromLane="1" toLane="1" via=":t270_0_0" dir="s" state="M"/>
    <connection from="c11_t270" to="t270_v270_240" fromLane="1" toLane="1" via=":t270_1_0" dir="l" state="m"/>
    <connection from="l165_c00" to="c00_b130" fromLane="1" toLane="1" via=":c00_0_0" dir="l" state="M"/>
    <connection from="l165_c01" to="c01_t130" fromLane="1" toLane="1" via=":c01_1_0" dir="r" state="m"/>
    <connection from="l165_v130_165" to="v130_165_v130_110" fromLane="1" toLane="1" via=":v130_165_4_0" tl="v130_165" linkIndex="4" dir="r" state="o"/>
    <connection from="l165_v130_165" to="v130_165_v130_240" fromLane="1" toLane="1" via=":v130_165_5_0" tl="v130_165" linkIndex="5" dir="l" state="o"/>
    <connection from="r220_c10" to="c10_b270" fromLane="1" toLane="1" via=":c10_0_0" dir="r" state="M"/>
    <connection from="r220_c11" to="c11_t270" fromLane="1" toLane="1" via=":c11_0_0" dir="l" state="M"/>
    <connection from="r220_v270_220" to="v270_220_v270_240" fromLane="1" toLane="1" via=":v270_220_2_0" tl="v270_220" linkIndex="2" dir="r" state="o"/>
    <connection from="r220_v270_220" to="v270_220_v270_110" fromLane="1" toLane="1" via=":v270_220_3_0" tl="v270_220" linkIndex="3" dir="l" state="o"/>
    <connection from="t130_c01" to="c01_l165" fromLane="1" toLane="1" via=":c01_0_0" dir="l" state="M"/>
    <connection from="t130_t270" to="t270_v270_240" fromLane="1" toLane="1" via=":t270_4_0" dir="r" state="m"/>
    <connection from="t130_t270" to="t270_c11" fromLane="1" toLane="1" via=":t270_5_0" dir="s" state="M"/>
    <connection from="t130_v130_240" to="v130_240_v130_165" fromLane="1" toLane="1" via=":v130_240_0_0" dir="s" state="M"/>
    <connection from="t130_v130_240" to="v130_240_v270_240" fromLane="1" toLane="1" via=":v130_240_1_0" dir="l" state="m"/>
    <connection from="t270_c11" to="c11_r220" fromLane="1" toLane="1" via=":c11_1_0" dir="r" state="m"/>
    <connection from="t270_t130" to="t130_c01" fromLane="1" toLane="1" via=":t130_0_0" dir="s" state="M"/>
    <connection from="t270_t130" to="t130_v130_240" fromLane="1" toLane="1" via=":t130_1_0" dir="l" state="m"/>
    <connection from="t270_v270_240" to="v270_240_v130_240" fromLane="1" toLane="1" via=":v270_240_0_0" dir="r" state="m"/>
    <connection from="t270_v270_240" to="v270_240_v270_220" fromLane="1" toLane="1" via=":v270_240_1_0" dir="s" state="M"/>
    <connection from="v130_110_b130" to="b130_c00" fromLane="1" toLane="1" via=":b130_0_0" dir="r" state="m"/>
    <connection from="v130_110_b130" to="b130_b270" fromLane="1" toLane="1" via=":b130_1_0" dir="l" state="m"/>
    <connection from="v130_110_v130_165" to="v130_165_v130_240" fromLane="1" toLane="1" via=":v130_165_2_0" tl="v130_165" linkIndex="2" dir="s" state="o"/>
    <connection from="v130_110_v130_165" to="v130_165_l165" fromLane="1" toLane="1" via=":v130_165_3_0" tl="v130_165" linkIndex="3" dir="l" state="o"/>
    <connection from="v130_110_v270_110" to="v270_110_b270" fromLane="1" toLane="1" via=":v270_110_4_0" dir="r" state="m"/>
    <connection from="v130_110_v270_110" to="v270_110_v270_220" fromLane="1" toLane="1" via=":v270_110_5_0" dir="l" state="m"/>
    <connection from="v130_165_l165" to="l165_c01" fromLane="1" toLane="1" via=":l165_2_0" dir="r" state="m"/>
    <connection from="v130_165_l165" to="l165_c00" fromLane="1" toLane="1" via=":l165_3_0" dir="l" state="m"/>
    <connection from="v130_165_v130_110" to="v130_110_b130" fromLane="1" toLane="1" via=":v130_110_0_0" dir="s" state="M"/>
    <connection from="v130_165_v130_110" to="v130_110_v270_110" fromLane="1" toLane="1" via=":v130_110_1_0" dir="l" state="m"/>
    <connection from="v130_165_v130_240" to="v130_240_v270_240" fromLane="1" toLane="1" via=":v130_240_4_0" dir="r" state="m"/>
    <connection from="v130_165_v130_240" to="v130_240_t130" fromLane="1" toLane="1" via=":v130_240_5_0" dir="s" state="M"/>
    <connection from="v130_240_t130" to="t130_t270" fromLane="1" toLane="1" via=":t130_2_0" dir="r" state="m"/>
    <connection from="v130_240_t130" to="t130_c01" fromLane="1" toLane="1" via=":t130_3_0" dir="l" state="m"/>
    <connection from="v130_240_v130_165" to="v130_165_l165" fromLane="1" toLane="1" via=":v130_165_0_0" tl="v130_165" linkIndex="0" dir="r" state="o"/>
    <connection from="v130_240_v130_165" to="v130_165_v130_110" fromLane="1" toLane="1" via=":v130_165_1_0" tl="v130_165" linkIndex="1" dir="s" state="o"/>
    <connection from="v130_240_v270_240" to="v270_240_v270_220" fromLane="1" toLane="1" via=":v270_240_4_0" dir="r" state="m"/>
    <connection from="v130_240_v270_240" to="v270_240_t270" fromLane="1" toLane="1" via=":v270_240_5_0" dir="l" state="m"/>
    <connection from="v270_110_b270" to="b270_b130" fromLane="1" toLane="1" via=":b270_0_0" dir="r" state="m"/>
    <connection from="v270_110_b270" to="b270_c10" fromLane="1" toLane="1" via=":b270_1_0" dir="l" state="m"/>
    <connection from="v270_110_v130_110" to="v130_110_v130_165" fromLane="1" toLane="1" via=":v130_110_2_0" dir="r" state="m"/>
    <connection from="v270_110_v130_110" to="v130_110_b130" fromLane="1" toLane="1" via=":v130_110_3_0" dir="l" state="m"/>
    <connection from="v270_110_v270_220" to="v270_220_r220" fromLane="1" toLane="1" via=":v270_220_4_0" tl="v270_220" linkIndex="4" dir="r" state="o"/>
    <connection from="v270_110_v270_220" to="v270_220_v270_240" fromLane="1" toLane="1" via=":v270_220_5_0" tl="v270_220" linkIndex="5" dir="s" state="o"/>
    <connection from="v270_220_r220" to="r220_c10" fromLane="1" toLane="1" via=":r220_4_0" dir="r" state="m"/>
    <connection from="v270_220_r220" to="r220_c11" fromLane="1" toLane="1" via=":r220_5_0" dir="l" state="m"/>
    <connection from="v270_220_v270_110" to="v270_110_v130_110" fromLane="1" toLane="1" via=":v270_110_0_0" dir="r" state="m"/>
    <connection from="v270_220_v270_110" to="v270_110_b270" fromLane="1" toLane="1" via=":v270_110_1_0" dir="s" state="M"/>
    <connection from="v270_220_v270_240" to="v270_240_t270" fromLane="1" toLane="1" via=":v270_240_2_0" dir="s" state="M"/>
    <connection from="v270_220_v270_240" to="v270_240_v130_240" fromLane="1" toLane="1" via=":v270_240_3_0" dir="l" state="m"/>
    <connection from="v270_240_t270" to="t270_c11" fromLane="1" toLane="1" via=":t270_2_0" dir="r" state="m"/>
    <connection from="v270_240_t270" to="t270_t130" fromLane="1" toLane="1" via=":t270_3_0" dir="l" state="m"/>
    <connection from="v270_240_v130_240" to="v130_240_t130" fromLane="1" toLane="1" via=":v130_240_2_0" dir="r" state="m"/>
    <connection from="v270_240_v130_240" to="v130_240_v130_165" fromLane="1" toLane="1" via=":v130_240_3_0" dir="l" state="m"/>
    <connection from="v270_240_v270_220" to="v270_220_v270_110" fromLane="1" toLane="1" via=":v270_220_0_0" tl="v270_220" linkIndex="0" dir="s" state="o"/>
    <connection from="v270_240_v270_220" to="v270_220_r220" fromLane="1" toLane="1" via=":v270_220_1_0" tl="v270_220" linkIndex="1" dir="l" state="o"/>

    <connection from=":b130_0" to="b130_c00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b130_1" to="b130_b270" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b130_2" to="b130_v130_110" fromLane="0" toLane="1" via=":b130_6_0" dir="r" state="m"/>
    <connection from=":b130_6" to="b130_v130_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b130_3" to="b130_c00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b130_4" to="b130_b270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b130_5" to="b130_v130_110" fromLane="0" toLane="1" via=":b130_7_0" dir="l" state="m"/>
    <connection from=":b130_7" to="b130_v130_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b270_0" to="b270_b130" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b270_1" to="b270_c10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b270_2" to="b270_v270_110" fromLane="0" toLane="1" via=":b270_6_0" dir="r" state="m"/>
    <connection from=":b270_6" to="b270_v270_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b270_3" to="b270_b130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b270_4" to="b270_c10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b270_5" to="b270_v270_110" fromLane="0" toLane="1" via=":b270_7_0" dir="l" state="m"/>
    <connection from=":b270_7" to="b270_v270_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c00_0" to="c00_b130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c00_1" to="c00_l165" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c01_0" to="c01_l165" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c01_1" to="c01_t130" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c10_0" to="c10_b270" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c10_1" to="c10_r220" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c11_0" to="c11_t270" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c11_1" to="c11_r220" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":l165_0" to="l165_c00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l165_1" to="l165_v130_165" fromLane="0" toLane="1" via=":l165_6_0" dir="l" state="m"/>
    <connection from=":l165_6" to="l165_v130_165" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l165_2" to="l165_c01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":l165_3" to="l165_c00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":l165_4" to="l165_v130_165" fromLane="0" toLane="1" via=":l165_7_0" dir="r" state="m"/>
    <connection from=":l165_7" to="l165_v130_165" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l165_5" to="l165_c01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r220_0" to="r220_v270_220" fromLane="0" toLane="1" via=":r220_6_0" dir="r" state="m"/>
    <connection from=":r220_6" to="r220_v270_220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r220_1" to="r220_c10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r220_2" to="r220_c11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r220_3" to="r220_v270_220" fromLane="0" toLane="1" via=":r220_7_0" dir="l" state="m"/>
    <connection from=":r220_7" to="r220_v270_220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r220_4" to="r220_c10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":r220_5" to="r220_c11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t130_0" to="t130_c01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t130_1" to="t130_v130_240" fromLane="0" toLane="1" via=":t130_6_0" dir="l" state="m"/>
    <connection from=":t130_6" to="t130_v130_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t130_2" to="t130_t270" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t130_3" to="t130_c01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t130_4" to="t130_v130_240" fromLane="0" toLane="1" via=":t130_7_0" dir="r" state="m"/>
    <connection from=":t130_7" to="t130_v130_240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t130_5" to="t130_t270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t270_0" to="t270_t130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t270_1" to="t270_v270_240" fromLane="0" toLane="1" via=":t270_6_0" dir="l" state="m"/>
    <connection from=":t270_6" to="t270_v270_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t270_2" to="t270_c11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":t270_3" to="t270_t130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t270_4" to="t270_v270_240" fromLane="0" toLane="1" via=":t270_7_0" dir="r" state="m"/>
    <connection from=":t270_7" to="t270_v270_240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t270_5" to="t270_c11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v130_110_0" to="v130_110_b130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v130_110_1" to="v130_110_v270_110" fromLane="0" toLane="1" via=":v130_110_6_0" dir="l" state="m"/>
    <connection from=":v130_110_6" to="v130_110_v270_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v130_110_2" to="v130_110_v130_165" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":v130_110_3" to="v130_110_b130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":v130_110_4" to="v130_110_v270_110" fromLane="0" toLane="1" via=":v130_110_7_0" dir="r" state="m"/>
    <connection from=":v130_110_7" to="v130_110_v270_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v130_110_5" to="v130_110_v130_165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v130_165_0" to="v130_165_l165" fromLane="0" toLane="1" via=":v130_165_6_0" dir="r" state="m"/>
    <connection from=":v130_165_6" to="v130_165_l165" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v130_165_1" to="v130_165_v130_110" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v130_165_2" to="v130_165_v130_240" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v130_165_3" to="v130_165_l165" fromLane="0" toLane="1" via=":v130_165_7_0" dir="l" state="m"/>
    <connection from=":v130_165_7" to="v130_165_l165" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v130_165_4" to="v130_165_v130_110" fromLane="0" toLane="1" via=":v130_165_8_0" dir="r" state="m"/>
    <connection from=":v130_165_8" to="v130_165_v130_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v130_165_5" to="v130_165_v130_240" fromLane="0" toLane="1" via=":v130_165_9_0" dir="l" state="m"/>
    <connection from=":v130_165_9" to="v130_165_v130_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v130_240_0" to="v130_240_v130_165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v130_240_1" to="v130_240_v270_240" fromLane="0" toLane="1" via=":v130_240_6_0" dir="l" state="m"/>
    <connection from=":v130_240_6" to="v130_240_v270_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v130_240_2" to="v130_240_t130" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":v130_240_3" to="v130_240_v130_165" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":v130_240_4" to="v130_240_v270_240" fromLane="0" toLane="1" via=":v130_240_7_0" dir="r" state="m"/>
    <connection from=":v130_240_7" to="v130_240_v270_240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v130_240_5" to="v130_240_t130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_110_0" to="v270_110_v130_110" fromLane="0" toLane="1" via=":v270_110_6_0" dir="r" state="m"/>
    <connection from=":v270_110_6" to="v270_110_v130_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v270_110_1" to="v270_110_b270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_110_2" to="v270_110_v270_220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_110_3" to="v270_110_v130_110" fromLane="0" toLane="1" via=":v270_110_7_0" dir="l" state="m"/>
    <connection from=":v270_110_7" to="v270_110_v130_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v270_110_4" to="v270_110_b270" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":v270_110_5" to="v270_110_v270_220" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":v270_220_0" to="v270_220_v270_110" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_220_1" to="v270_220_r220" fromLane="0" toLane="1" via=":v270_220_6_0" dir="l" state="m"/>
    <connection from=":v270_220_6" to="v270_220_r220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v270_220_2" to="v270_220_v270_240" fromLane="0" toLane="1" via=":v270_220_7_0" dir="r" state="m"/>
    <connection from=":v270_220_7" to="v270_220_v270_240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v270_220_3" to="v270_220_v270_110" fromLane="0" toLane="1" via=":v270_220_8_0" dir="l" state="m"/>
    <connection from=":v270_220_8" to="v270_220_v270_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v270_220_4" to="v270_220_r220" fromLane="0" toLane="1" via=":v270_220_9_0" dir="r" state="m"/>
    <connection from=":v270_220_9" to="v270_220_r220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v270_220_5" to="v270_220_v270_240" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_240_0" to="v270_240_v130_240" fromLane="0" toLane="1" via=":v270_240_6_0" dir="r" state="m"/>
    <connection from=":v270_240_6" to="v270_240_v130_240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":v270_240_1" to="v270_240_v270_220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_240_2" to="v270_240_t270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":v270_240_3" to="v270_240_v130_240" fromLane="0" toLane="1" via=":v270_240_7_0" dir="l" state="m"/>
    <connection from=":v270_240_7" to="v270_240_v130_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":v270_240_4" to="v270_240_v270_220" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":v270_240_5" to="v270_240_t270" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":b130_c0" to=":b130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_c1" to=":b130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_c2" to=":b130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_w0" to=":b130_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b130_w0" to="b130_c00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_110_b130" to=":b130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_w1" to=":b130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b130_w1" to="b130_v130_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b270_b130" to=":b130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_w2" to=":b130_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b130_w2" to="b130_b270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c00_b130" to=":b130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_c0" to=":b270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_c1" to=":b270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_c2" to=":b270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_w0" to=":b270_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b270_w0" to="b270_b130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_110_b270" to=":b270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_w1" to=":b270_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b270_w1" to="b270_v270_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c10_b270" to=":b270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_w2" to=":b270_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b270_w2" to="b270_c10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b130_b270" to=":b270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00_c0" to=":c00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00_w0" to="c00_b130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l165_c00" to=":c00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00_w1" to=":c00_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c00_w1" to="c00_l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b130_c00" to=":c00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01_c0" to=":c01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01_w0" to="c01_l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t130_c01" to=":c01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01_w1" to=":c01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c01_w1" to="c01_t130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l165_c01" to=":c01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10_c0" to=":c10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10_w0" to="c10_b270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r220_c10" to=":c10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10_w1" to=":c10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c10_w1" to="c10_r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b270_c10" to=":c10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11_c0" to=":c11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11_w0" to="c11_t270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r220_c11" to=":c11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11_w1" to=":c11_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c11_w1" to="c11_r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t270_c11" to=":c11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_c0" to=":l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_c1" to=":l165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_c2" to=":l165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_w0" to=":l165_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l165_w0" to="l165_c00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c01_l165" to=":l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_w1" to=":l165_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l165_w1" to="l165_c01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_165_l165" to=":l165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_w2" to=":l165_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":l165_w2" to="l165_v130_165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c00_l165" to=":l165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_c0" to=":r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_c1" to=":r220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_c2" to=":r220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_w0" to=":r220_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r220_w0" to="r220_v270_220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c11_r220" to=":r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_w1" to=":r220_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r220_w1" to="r220_c11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c10_r220" to=":r220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_w2" to=":r220_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":r220_w2" to="r220_c10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_220_r220" to=":r220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_c0" to=":t130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_c1" to=":t130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_c2" to=":t130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_w0" to=":t130_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t130_w0" to="t130_c01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t270_t130" to=":t130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_w1" to=":t130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t130_w1" to="t130_t270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_240_t130" to=":t130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_w2" to=":t130_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t130_w2" to="t130_v130_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c01_t130" to=":t130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_c0" to=":t270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_c1" to=":t270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_c2" to=":t270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_w0" to=":t270_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t270_w0" to="t270_t130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c11_t270" to=":t270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_w1" to=":t270_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t270_w1" to="t270_c11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_240_t270" to=":t270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_w2" to=":t270_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t270_w2" to="t270_v270_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t130_t270" to=":t270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_110_c0" to=":v130_110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_110_c1" to=":v130_110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_110_c2" to=":v130_110_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_110_w0" to=":v130_110_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v130_110_w0" to="v130_110_b130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_165_v130_110" to=":v130_110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_110_w1" to=":v130_110_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v130_110_w1" to="v130_110_v130_165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_110_v130_110" to=":v130_110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_110_w2" to=":v130_110_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v130_110_w2" to="v130_110_v270_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b130_v130_110" to=":v130_110_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_165_c0" to=":v130_165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_165_c1" to=":v130_165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_165_c2" to=":v130_165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_165_w0" to=":v130_165_c2" fromLane="0" toLane="0" tl="v130_165" linkIndex="8" dir="s" state="M"/>
    <connection from=":v130_165_w0" to="v130_165_l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_240_v130_165" to=":v130_165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_165_w1" to=":v130_165_c0" fromLane="0" toLane="0" tl="v130_165" linkIndex="6" dir="s" state="M"/>
    <connection from=":v130_165_w1" to="v130_165_v130_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_110_v130_165" to=":v130_165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_165_w2" to=":v130_165_c1" fromLane="0" toLane="0" tl="v130_165" linkIndex="7" dir="s" state="M"/>
    <connection from=":v130_165_w2" to="v130_165_v130_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l165_v130_165" to=":v130_165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_240_c0" to=":v130_240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_240_c1" to=":v130_240_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_240_c2" to=":v130_240_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_240_w0" to=":v130_240_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v130_240_w0" to="v130_240_v130_165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t130_v130_240" to=":v130_240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_240_w1" to=":v130_240_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v130_240_w1" to="v130_240_t130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_240_v130_240" to=":v130_240_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v130_240_w2" to=":v130_240_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v130_240_w2" to="v130_240_v270_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_165_v130_240" to=":v130_240_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_110_c0" to=":v270_110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_110_c1" to=":v270_110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_110_c2" to=":v270_110_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_110_w0" to=":v270_110_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v270_110_w0" to="v270_110_v130_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_220_v270_110" to=":v270_110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_110_w1" to=":v270_110_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v270_110_w1" to="v270_110_v270_220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b270_v270_110" to=":v270_110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_110_w2" to=":v270_110_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v270_110_w2" to="v270_110_b270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_110_v270_110" to=":v270_110_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_220_c0" to=":v270_220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_220_c1" to=":v270_220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_220_c2" to=":v270_220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_220_w0" to=":v270_220_c2" fromLane="0" toLane="0" tl="v270_220" linkIndex="8" dir="s" state="M"/>
    <connection from=":v270_220_w0" to="v270_220_v270_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_240_v270_220" to=":v270_220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_220_w1" to=":v270_220_c0" fromLane="0" toLane="0" tl="v270_220" linkIndex="6" dir="s" state="M"/>
    <connection from=":v270_220_w1" to="v270_220_v270_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r220_v270_220" to=":v270_220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_220_w2" to=":v270_220_c1" fromLane="0" toLane="0" tl="v270_220" linkIndex="7" dir="s" state="M"/>
    <connection from=":v270_220_w2" to="v270_220_r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_110_v270_220" to=":v270_220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_240_c0" to=":v270_240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_240_c1" to=":v270_240_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_240_c2" to=":v270_240_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_240_w0" to=":v270_240_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v270_240_w0" to="v270_240_v130_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t270_v270_240" to=":v270_240_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_240_w1" to=":v270_240_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v270_240_w1" to="v270_240_t270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_220_v270_240" to=":v270_240_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":v270_240_w2" to=":v270_240_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":v270_240_w2" to="v270_240_v270_220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_240_v270_240" to=":v270_240_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
