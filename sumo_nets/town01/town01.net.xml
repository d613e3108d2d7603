<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,330.00" origBoundary="0.00,0.00,400.00,330.00" projParameter="!"/>

    <edge id=":b130_0" function="internal">
        <lane id=":b130_0_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="128.25,12.50 127.58,7.80 125.56,4.44 122.20,2.42 117.50,1.75"/>
    </edge>
    <edge id=":b130_1" function="internal">
        <lane id=":b130_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="128.25,12.50 129.14,6.27 131.81,1.81 136.27,-0.86 142.50,-1.75"/>
    </edge>
    <edge id=":b130_2" function="internal">
        <lane id=":b130_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="142.50,1.75 137.80,2.42 134.44,4.44 132.42,7.80 132.32,8.50"/>
    </edge>
    <edge id=":b130_3" function="internal">
        <lane id=":b130_3_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="142.50,1.75 117.50,1.75"/>
    </edge>
    <edge id=":b130_6" function="internal">
        <lane id=":b130_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="132.32,8.50 131.75,12.50"/>
    </edge>
    <edge id=":b130_4" function="internal">
        <lane id=":b130_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="117.50,-1.75 142.50,-1.75"/>
    </edge>
    <edge id=":b130_5" function="internal">
        <lane id=":b130_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="117.50,-1.75 123.51,-0.89"/>
    </edge>
    <edge id=":b130_7" function="internal">
        <lane id=":b130_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="123.51,-0.89 123.73,-0.86 128.19,1.81 130.86,6.27 131.75,12.50"/>
    </edge>
    <edge id=":b130_c0" function="crossing" crossingEdges="b130_v130_110 v130_110_b130">
        <lane id=":b130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,10.50 126.50,10.50" outlineShape="133.60,12.50 126.40,12.50 126.25,9.75 125.83,8.50 134.17,8.50 133.75,9.75"/>
    </edge>
    <edge id=":b130_c1" function="crossing" crossingEdges="b130_b270 b270_b130">
        <lane id=":b130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="140.50,-3.50 140.50,3.50" outlineShape="142.50,-3.50 142.50,3.50 139.75,3.75 138.50,4.17 138.50,-3.50"/>
    </edge>
    <edge id=":b130_c2" function="crossing" crossingEdges="b130_c00 c00_b130">
        <lane id=":b130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="119.50,3.50 119.50,-3.50" outlineShape="117.50,3.50 117.50,-3.50 121.50,-3.50 121.50,4.17 120.25,3.75"/>
    </edge>
    <edge id=":b130_w0" function="walkingarea">
        <lane id=":b130_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="117.50,3.50 117.50,5.50 124.50,12.50 126.50,12.50 126.25,9.75 125.50,7.50 124.25,5.75 122.50,4.50 120.25,3.75"/>
    </edge>
    <edge id=":b130_w1" function="walkingarea">
        <lane id=":b130_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="133.50,12.50 135.50,12.50 142.50,5.50 142.50,3.50 139.75,3.75 137.50,4.50 135.75,5.75 134.50,7.50 133.75,9.75"/>
    </edge>
    <edge id=":b130_w2" function="walkingarea">
        <lane id=":b130_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="138.50,-3.50 142.50,-3.50 142.50,-5.50 117.50,-5.50 117.50,-3.50 121.50,-3.50"/>
    </edge>
    <edge id=":b270_0" function="internal">
        <lane id=":b270_0_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="268.25,12.50 267.58,7.80 265.56,4.44 262.20,2.42 257.50,1.75"/>
    </edge>
    <edge id=":b270_1" function="internal">
        <lane id=":b270_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="268.25,12.50 269.14,6.27 271.81,1.81 276.27,-0.86 282.50,-1.75"/>
    </edge>
    <edge id=":b270_2" function="internal">
        <lane id=":b270_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="282.50,1.75 277.80,2.42 274.44,4.44 272.42,7.80 272.32,8.50"/>
    </edge>
    <edge id=":b270_3" function="internal">
        <lane id=":b270_3_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="282.50,1.75 257.50,1.75"/>
    </edge>
    <edge id=":b270_6" function="internal">
        <lane id=":b270_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="272.32,8.50 271.75,12.50"/>
    </edge>
    <edge id=":b270_4" function="internal">
        <lane id=":b270_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="257.50,-1.75 282.50,-1.75"/>
    </edge>
    <edge id=":b270_5" function="internal">
        <lane id=":b270_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="257.50,-1.75 263.51,-0.89"/>
    </edge>
    <edge id=":b270_7" function="internal">
        <lane id=":b270_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="263.51,-0.89 263.73,-0.86 268.19,1.81 270.86,6.27 271.75,12.50"/>
    </edge>
    <edge id=":b270_c0" function="crossing" crossingEdges="b270_v270_110 v270_110_b270">
        <lane id=":b270_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,10.50 266.50,10.50" outlineShape="273.50,12.50 266.50,12.50 266.25,9.75 265.83,8.50 274.17,8.50 273.75,9.75"/>
    </edge>
    <edge id=":b270_c1" function="crossing" crossingEdges="b270_c10 c10_b270">
        <lane id=":b270_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="280.50,-3.50 280.50,3.50" outlineShape="282.50,-3.50 282.50,3.50 279.75,3.75 278.50,4.17 278.50,-3.50"/>
    </edge>
    <edge id=":b270_c2" function="crossing" crossingEdges="b270_b130 b130_b270">
        <lane id=":b270_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.50,3.50 259.50,-3.50" outlineShape="257.50,3.50 257.50,-3.50 261.50,-3.50 261.50,4.17 260.25,3.75"/>
    </edge>
    <edge id=":b270_w0" function="walkingarea">
        <lane id=":b270_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="257.50,3.50 257.50,5.50 264.50,12.50 266.50,12.50 266.25,9.75 265.50,7.50 264.25,5.75 262.50,4.50 260.25,3.75"/>
    </edge>
    <edge id=":b270_w1" function="walkingarea">
        <lane id=":b270_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="273.50,12.50 275.50,12.50 282.50,5.50 282.50,3.50 279.75,3.75 277.50,4.50 275.75,5.75 274.50,7.50 273.75,9.75"/>
    </edge>
    <edge id=":b270_w2" function="walkingarea">
        <lane id=":b270_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="278.50,-3.50 282.50,-3.50 282.50,-5.50 257.50,-5.50 257.50,-3.50 261.50,-3.50"/>
    </edge>
    <edge id=":c00_0" function="internal">
        <lane id=":c00_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="-1.75,5.50 -1.30,2.33 0.06,0.06 2.33,-1.30 5.50,-1.75"/>
    </edge>
    <edge id=":c00_1" function="internal">
        <lane id=":c00_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="5.50,1.75 3.86,1.98 2.69,2.69 1.98,3.86 1.75,5.50"/>
    </edge>
    <edge id=":c00_c0" function="crossing" crossingEdges="c00_l165 l165_c00">
        <lane id=":c00_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,3.50 -3.50,3.50" outlineShape="3.50,5.50 -3.50,5.50 -4.98,1.50 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.50,1.50 3.50,1.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":c00_w0" function="walkingarea">
        <lane id=":c00_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="5.50,-3.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.25,2.75 -2.50,0.50 -1.25,-1.25 0.50,-2.50 2.75,-3.25"/>
    </edge>
    <edge id=":c00_w1" function="walkingarea">
        <lane id=":c00_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.50,5.50 5.50,5.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":c01_0" function="internal">
        <lane id=":c01_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="5.50,331.75 2.33,331.30 0.06,329.94 -1.30,327.67 -1.75,324.50"/>
    </edge>
    <edge id=":c01_1" function="internal">
        <lane id=":c01_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="1.75,324.50 1.98,326.14 2.69,327.31 3.86,328.02 5.50,328.25"/>
    </edge>
    <edge id=":c01_c0" function="crossing" crossingEdges="c01_t130 t130_c01">
        <lane id=":c01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,326.50 3.50,333.50" outlineShape="5.50,326.50 5.50,333.50 1.50,334.98 2.14,335.19 5.50,335.50 5.50,333.50 1.50,333.50 1.50,326.50 3.50,324.50 3.56,325.11 3.72,325.61 4.00,326.00 4.39,326.28 4.89,326.44"/>
    </edge>
    <edge id=":c01_w0" function="walkingarea">
        <lane id=":c01_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="-3.50,324.50 -5.50,324.50 -5.19,327.86 -4.28,330.61 -2.75,332.75 -0.61,334.28 2.14,335.19 5.50,335.50 5.50,333.50 2.75,333.25 0.50,332.50 -1.25,331.25 -2.50,329.50 -3.25,327.25"/>
    </edge>
    <edge id=":c01_w1" function="walkingarea">
        <lane id=":c01_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.50,326.50 5.50,324.50 3.50,324.50 3.56,325.11 3.72,325.61 4.00,326.00 4.39,326.28 4.89,326.44"/>
    </edge>
    <edge id=":c10_0" function="internal">
        <lane id=":c10_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="398.25,5.50 398.02,3.86 397.31,2.69 396.14,1.98 394.50,1.75"/>
    </edge>
    <edge id=":c10_1" function="internal">
        <lane id=":c10_1_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="394.50,-1.75 397.67,-1.30 399.94,0.06 401.30,2.33 401.75,5.50"/>
    </edge>
    <edge id=":c10_c0" function="crossing" crossingEdges="c10_r220 r220_c10">
        <lane id=":c10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,3.50 396.50,3.50" outlineShape="403.50,5.50 396.50,5.50 394.50,3.50 394.50,5.50 396.45,5.50 396.50,1.50 403.50,1.50 404.98,1.50 404.28,-0.61 402.75,-2.75 400.61,-4.28 397.86,-5.19 394.50,-5.50 394.50,-3.50 397.25,-3.25 399.50,-2.50 401.25,-1.25 402.50,0.50 403.25,2.75"/>
    </edge>
    <edge id=":c10_w0" function="walkingarea">
        <lane id=":c10_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="394.50,3.50 394.50,5.50 396.50,5.50 396.44,4.89 396.28,4.39 396.00,4.00 395.61,3.72 395.11,3.56"/>
    </edge>
    <edge id=":c10_w1" function="walkingarea">
        <lane id=":c10_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="403.50,5.50 405.50,5.50 405.19,2.14 404.28,-0.61 402.75,-2.75 400.61,-4.28 397.86,-5.19 394.50,-5.50 394.50,-3.50 397.25,-3.25 399.50,-2.50 401.25,-1.25 402.50,0.50 403.25,2.75"/>
    </edge>
    <edge id=":c11_0" function="internal">
        <lane id=":c11_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="401.75,324.50 401.30,327.67 399.94,329.94 397.67,331.30 394.50,331.75"/>
    </edge>
    <edge id=":c11_1" function="internal">
        <lane id=":c11_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="394.50,328.25 396.14,328.02 397.31,327.31 398.02,326.14 398.25,324.50"/>
    </edge>
    <edge id=":c11_c0" function="crossing" crossingEdges="c11_r220 r220_c11">
        <lane id=":c11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,326.50 403.50,326.50" outlineShape="396.50,324.50 403.50,324.50 404.98,328.50 405.19,327.86 405.50,324.50 403.50,324.50 403.50,328.50 396.50,328.50 394.50,326.50 395.11,326.44 395.61,326.28 396.00,326.00 396.28,325.61 396.44,325.11"/>
    </edge>
    <edge id=":c11_w0" function="walkingarea">
        <lane id=":c11_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="394.50,333.50 394.50,335.50 397.86,335.19 400.61,334.28 402.75,332.75 404.28,330.61 405.19,327.86 405.50,324.50 403.50,324.50 403.25,327.25 402.50,329.50 401.25,331.25 399.50,332.50 397.25,333.25"/>
    </edge>
    <edge id=":c11_w1" function="walkingarea">
        <lane id=":c11_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="396.50,324.50 394.50,324.50 394.50,326.50 395.11,326.44 395.61,326.28 396.00,326.00 396.28,325.61 396.44,325.11"/>
    </edge>
    <edge id=":l165_0" function="internal">
        <lane id=":l165_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="-1.75,177.50 -1.75,152.50"/>
    </edge>
    <edge id=":l165_1" function="internal">
        <lane id=":l165_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="-1.75,177.50 -0.89,171.49"/>
    </edge>
    <edge id=":l165_6" function="internal">
        <lane id=":l165_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="-0.89,171.49 -0.86,171.27 1.81,166.81 6.27,164.14 12.50,163.25"/>
    </edge>
    <edge id=":l165_2" function="internal">
        <lane id=":l165_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="12.50,166.75 7.80,167.42 4.44,169.44 2.42,172.80 1.75,177.50"/>
    </edge>
    <edge id=":l165_3" function="internal">
        <lane id=":l165_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="12.50,166.75 6.27,165.86 1.81,163.19 -0.86,158.73 -1.75,152.50"/>
    </edge>
    <edge id=":l165_4" function="internal">
        <lane id=":l165_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="1.75,152.50 2.42,157.20 4.44,160.56 7.80,162.58 8.50,162.68"/>
    </edge>
    <edge id=":l165_5" function="internal">
        <lane id=":l165_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="1.75,152.50 1.75,177.50"/>
    </edge>
    <edge id=":l165_7" function="internal">
        <lane id=":l165_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="8.50,162.68 12.50,163.25"/>
    </edge>
    <edge id=":l165_c0" function="crossing" crossingEdges="l165_c01 c01_l165">
        <lane id=":l165_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,175.50 -3.50,175.50" outlineShape="3.50,177.50 -3.50,177.50 -3.50,173.50 4.17,173.50 3.75,174.75"/>
    </edge>
    <edge id=":l165_c1" function="crossing" crossingEdges="l165_v130_165 v130_165_l165">
        <lane id=":l165_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="10.50,161.50 10.50,168.50" outlineShape="12.50,161.40 12.50,168.60 9.75,168.75 8.50,169.17 8.50,160.83 9.75,161.25"/>
    </edge>
    <edge id=":l165_c2" function="crossing" crossingEdges="l165_c00 c00_l165">
        <lane id=":l165_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,154.50 3.50,154.50" outlineShape="-3.50,152.50 3.50,152.50 3.75,155.25 4.17,156.50 -3.50,156.50"/>
    </edge>
    <edge id=":l165_w0" function="walkingarea">
        <lane id=":l165_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="-3.50,156.50 -3.50,152.50 -5.50,152.50 -5.50,177.50 -3.50,177.50 -3.50,173.50"/>
    </edge>
    <edge id=":l165_w1" function="walkingarea">
        <lane id=":l165_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.50,177.50 5.50,177.50 12.50,170.50 12.50,168.50 9.75,168.75 7.50,169.50 5.75,170.75 4.50,172.50 3.75,174.75"/>
    </edge>
    <edge id=":l165_w2" function="walkingarea">
        <lane id=":l165_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.50,161.50 12.50,159.50 5.50,152.50 3.50,152.50 3.75,155.25 4.50,157.50 5.75,159.25 7.50,160.50 9.75,161.25"/>
    </edge>
    <edge id=":r220_0" function="internal">
        <lane id=":r220_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="398.25,232.50 397.58,227.80 395.56,224.44 392.20,222.42 391.50,222.32"/>
    </edge>
    <edge id=":r220_1" function="internal">
        <lane id=":r220_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="398.25,232.50 398.25,207.50"/>
    </edge>
    <edge id=":r220_6" function="internal">
        <lane id=":r220_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="391.50,222.32 387.50,221.75"/>
    </edge>
    <edge id=":r220_2" function="internal">
        <lane id=":r220_2_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="401.75,207.50 401.75,232.50"/>
    </edge>
    <edge id=":r220_3" function="internal">
        <lane id=":r220_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="401.75,207.50 400.89,213.51"/>
    </edge>
    <edge id=":r220_7" function="internal">
        <lane id=":r220_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="400.89,213.51 400.86,213.73 398.19,218.19 393.73,220.86 387.50,221.75"/>
    </edge>
    <edge id=":r220_4" function="internal">
        <lane id=":r220_4_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="387.50,218.25 392.20,217.58 395.56,215.56 397.58,212.20 398.25,207.50"/>
    </edge>
    <edge id=":r220_5" function="internal">
        <lane id=":r220_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="387.50,218.25 393.73,219.14 398.19,221.81 400.86,226.27 401.75,232.50"/>
    </edge>
    <edge id=":r220_c0" function="crossing" crossingEdges="r220_c11 c11_r220">
        <lane id=":r220_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,230.50 396.50,230.50" outlineShape="403.50,232.50 396.50,232.50 396.25,229.75 395.83,228.50 403.50,228.50"/>
    </edge>
    <edge id=":r220_c1" function="crossing" crossingEdges="r220_c10 c10_r220">
        <lane id=":r220_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,209.50 403.50,209.50" outlineShape="396.50,207.50 403.50,207.50 403.50,211.50 395.83,211.50 396.25,210.25"/>
    </edge>
    <edge id=":r220_c2" function="crossing" crossingEdges="r220_v270_220 v270_220_r220">
        <lane id=":r220_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="389.50,223.50 389.50,216.50" outlineShape="387.50,223.60 387.50,216.40 390.25,216.25 391.50,215.83 391.50,224.17 390.25,223.75"/>
    </edge>
    <edge id=":r220_w0" function="walkingarea">
        <lane id=":r220_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="387.50,223.50 387.50,225.50 394.50,232.50 396.50,232.50 396.25,229.75 395.50,227.50 394.25,225.75 392.50,224.50 390.25,223.75"/>
    </edge>
    <edge id=":r220_w1" function="walkingarea">
        <lane id=":r220_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="403.50,228.50 403.50,232.50 405.50,232.50 405.50,207.50 403.50,207.50 403.50,211.50"/>
    </edge>
    <edge id=":r220_w2" function="walkingarea">
        <lane id=":r220_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="396.50,207.50 394.50,207.50 387.50,214.50 387.50,216.50 390.25,216.25 392.50,215.50 394.25,214.25 395.50,212.50 396.25,210.25"/>
    </edge>
    <edge id=":t130_0" function="internal">
        <lane id=":t130_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="142.50,331.75 117.50,331.75"/>
    </edge>
    <edge id=":t130_1" function="internal">
        <lane id=":t130_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="142.50,331.75 136.49,330.89"/>
    </edge>
    <edge id=":t130_6" function="internal">
        <lane id=":t130_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="136.49,330.89 136.27,330.86 131.81,328.19 129.14,323.73 128.25,317.50"/>
    </edge>
    <edge id=":t130_2" function="internal">
        <lane id=":t130_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="131.75,317.50 132.42,322.20 134.44,325.56 137.80,327.58 142.50,328.25"/>
    </edge>
    <edge id=":t130_3" function="internal">
        <lane id=":t130_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="131.75,317.50 130.86,323.73 128.19,328.19 123.73,330.86 117.50,331.75"/>
    </edge>
    <edge id=":t130_4" function="internal">
        <lane id=":t130_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="117.50,328.25 122.20,327.58 125.56,325.56 127.58,322.20 127.68,321.50"/>
    </edge>
    <edge id=":t130_5" function="internal">
        <lane id=":t130_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="117.50,328.25 142.50,328.25"/>
    </edge>
    <edge id=":t130_7" function="internal">
        <lane id=":t130_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="127.68,321.50 128.25,317.50"/>
    </edge>
    <edge id=":t130_c0" function="crossing" crossingEdges="t130_t270 t270_t130">
        <lane id=":t130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="140.50,326.50 140.50,333.50" outlineShape="142.50,326.50 142.50,333.50 138.50,333.50 138.50,325.83 139.75,326.25"/>
    </edge>
    <edge id=":t130_c1" function="crossing" crossingEdges="t130_v130_240 v130_240_t130">
        <lane id=":t130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,319.50 133.50,319.50" outlineShape="126.40,317.50 133.60,317.50 133.75,320.25 134.17,321.50 125.83,321.50 126.25,320.25"/>
    </edge>
    <edge id=":t130_c2" function="crossing" crossingEdges="t130_c01 c01_t130">
        <lane id=":t130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="119.50,333.50 119.50,326.50" outlineShape="117.50,333.50 117.50,326.50 120.25,326.25 121.50,325.83 121.50,333.50"/>
    </edge>
    <edge id=":t130_w0" function="walkingarea">
        <lane id=":t130_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="121.50,333.50 117.50,333.50 117.50,335.50 142.50,335.50 142.50,333.50 138.50,333.50"/>
    </edge>
    <edge id=":t130_w1" function="walkingarea">
        <lane id=":t130_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="142.50,326.50 142.50,324.50 135.50,317.50 133.50,317.50 133.75,320.25 134.50,322.50 135.75,324.25 137.50,325.50 139.75,326.25"/>
    </edge>
    <edge id=":t130_w2" function="walkingarea">
        <lane id=":t130_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="126.50,317.50 124.50,317.50 117.50,324.50 117.50,326.50 120.25,326.25 122.50,325.50 124.25,324.25 125.50,322.50 126.25,320.25"/>
    </edge>
    <edge id=":t270_0" function="internal">
        <lane id=":t270_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="282.50,331.75 257.50,331.75"/>
    </edge>
    <edge id=":t270_1" function="internal">
        <lane id=":t270_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="282.50,331.75 276.49,330.89"/>
    </edge>
    <edge id=":t270_6" function="internal">
        <lane id=":t270_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="276.49,330.89 276.27,330.86 271.81,328.19 269.14,323.73 268.25,317.50"/>
    </edge>
    <edge id=":t270_2" function="internal">
        <lane id=":t270_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="271.75,317.50 272.42,322.20 274.44,325.56 277.80,327.58 282.50,328.25"/>
    </edge>
    <edge id=":t270_3" function="internal">
        <lane id=":t270_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="271.75,317.50 270.86,323.73 268.19,328.19 263.73,330.86 257.50,331.75"/>
    </edge>
    <edge id=":t270_4" function="internal">
        <lane id=":t270_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="257.50,328.25 262.20,327.58 265.56,325.56 267.58,322.20 267.68,321.50"/>
    </edge>
    <edge id=":t270_5" function="internal">
        <lane id=":t270_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="257.50,328.25 282.50,328.25"/>
    </edge>
    <edge id=":t270_7" function="internal">
        <lane id=":t270_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="267.68,321.50 268.25,317.50"/>
    </edge>
    <edge id=":t270_c0" function="crossing" crossingEdges="t270_c11 c11_t270">
        <lane id=":t270_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="280.50,326.50 280.50,333.50" outlineShape="282.50,326.50 282.50,333.50 278.50,333.50 278.50,325.83 279.75,326.25"/>
    </edge>
    <edge id=":t270_c1" function="crossing" crossingEdges="t270_v270_240 v270_240_t270">
        <lane id=":t270_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,319.50 273.50,319.50" outlineShape="266.50,317.50 273.50,317.50 273.75,320.25 274.17,321.50 265.83,321.50 266.25,320.25"/>
    </edge>
    <edge id=":t270_c2" function="crossing" crossingEdges="t270_t130 t130_t270">
        <lane id=":t270_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.50,333.50 259.50,326.50" outlineShape="257.50,333.50 257.50,326.50 260.25,326.25 261.50,325.83 261.50,333.50"/>
    </edge>
    <edge id=":t270_w0" function="walkingarea">
        <lane id=":t270_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="261.50,333.50 257.50,333.50 257.50,335.50 282.50,335.50 282.50,333.50 278.50,333.50"/>
    </edge>
    <edge id=":t270_w1" function="walkingarea">
        <lane id=":t270_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="282.50,326.50 282.50,324.50 275.50,317.50 273.50,317.50 273.75,320.25 274.50,322.50 275.75,324.25 277.50,325.50 279.75,326.25"/>
    </edge>
    <edge id=":t270_w2" function="walkingarea">
        <lane id=":t270_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="266.50,317.50 264.50,317.50 257.50,324.50 257.50,326.50 260.25,326.25 262.50,325.50 264.25,324.25 265.50,322.50 266.25,320.25"/>
    </edge>
    <edge id=":v130_110_0" function="internal">
        <lane id=":v130_110_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="128.25,122.50 128.25,97.50"/>
    </edge>
    <edge id=":v130_110_1" function="internal">
        <lane id=":v130_110_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="128.25,122.50 129.11,116.49"/>
    </edge>
    <edge id=":v130_110_6" function="internal">
        <lane id=":v130_110_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="129.11,116.49 129.14,116.27 131.81,111.81 136.27,109.14 142.50,108.25"/>
    </edge>
    <edge id=":v130_110_2" function="internal">
        <lane id=":v130_110_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="142.50,111.75 137.80,112.42 134.44,114.44 132.42,117.80 131.75,122.50"/>
    </edge>
    <edge id=":v130_110_3" function="internal">
        <lane id=":v130_110_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="142.50,111.75 136.27,110.86 131.81,108.19 129.14,103.73 128.25,97.50"/>
    </edge>
    <edge id=":v130_110_4" function="internal">
        <lane id=":v130_110_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="131.75,97.50 132.42,102.20 134.44,105.56 137.80,107.58 138.50,107.68"/>
    </edge>
    <edge id=":v130_110_5" function="internal">
        <lane id=":v130_110_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="131.75,97.50 131.75,122.50"/>
    </edge>
    <edge id=":v130_110_7" function="internal">
        <lane id=":v130_110_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="138.50,107.68 142.50,108.25"/>
    </edge>
    <edge id=":v130_110_c0" function="crossing" crossingEdges="v130_110_v130_165 v130_165_v130_110">
        <lane id=":v130_110_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,120.50 126.50,120.50" outlineShape="133.60,122.50 126.40,122.50 126.50,118.50 134.17,118.50 133.75,119.75"/>
    </edge>
    <edge id=":v130_110_c1" function="crossing" crossingEdges="v130_110_v270_110 v270_110_v130_110">
        <lane id=":v130_110_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="140.50,106.50 140.50,113.50" outlineShape="142.50,106.40 142.50,113.60 139.75,113.75 138.50,114.17 138.50,105.83 139.75,106.25"/>
    </edge>
    <edge id=":v130_110_c2" function="crossing" crossingEdges="v130_110_b130 b130_v130_110">
        <lane id=":v130_110_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,99.50 133.50,99.50" outlineShape="126.40,97.50 133.60,97.50 133.75,100.25 134.17,101.50 126.50,101.50"/>
    </edge>
    <edge id=":v130_110_w0" function="walkingarea">
        <lane id=":v130_110_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="126.50,101.50 126.50,97.50 124.50,97.50 124.50,122.50 126.50,122.50 126.50,118.50"/>
    </edge>
    <edge id=":v130_110_w1" function="walkingarea">
        <lane id=":v130_110_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="133.50,122.50 135.50,122.50 142.50,115.50 142.50,113.50 139.75,113.75 137.50,114.50 135.75,115.75 134.50,117.50 133.75,119.75"/>
    </edge>
    <edge id=":v130_110_w2" function="walkingarea">
        <lane id=":v130_110_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="142.50,106.50 142.50,104.50 135.50,97.50 133.50,97.50 133.75,100.25 134.50,102.50 135.75,104.25 137.50,105.50 139.75,106.25"/>
    </edge>
    <edge id=":v130_165_0" function="internal">
        <lane id=":v130_165_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="128.25,177.50 127.58,172.80 125.56,169.44 122.20,167.42 121.50,167.32"/>
    </edge>
    <edge id=":v130_165_1" function="internal">
        <lane id=":v130_165_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="128.25,177.50 128.25,152.50"/>
    </edge>
    <edge id=":v130_165_6" function="internal">
        <lane id=":v130_165_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="121.50,167.32 117.50,166.75"/>
    </edge>
    <edge id=":v130_165_2" function="internal">
        <lane id=":v130_165_2_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="131.75,152.50 131.75,177.50"/>
    </edge>
    <edge id=":v130_165_3" function="internal">
        <lane id=":v130_165_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="131.75,152.50 130.89,158.51"/>
    </edge>
    <edge id=":v130_165_7" function="internal">
        <lane id=":v130_165_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="130.89,158.51 130.86,158.73 128.19,163.19 123.73,165.86 117.50,166.75"/>
    </edge>
    <edge id=":v130_165_4" function="internal">
        <lane id=":v130_165_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="117.50,163.25 122.20,162.58 125.56,160.56 127.58,157.20 127.68,156.50"/>
    </edge>
    <edge id=":v130_165_5" function="internal">
        <lane id=":v130_165_5_0" index="0" disallow="pedestrian" speed="8.33" length="18.94" width="3.50" shape="117.50,163.25 123.73,164.14 128.19,166.81 130.86,171.27 131.18,173.50"/>
    </edge>
    <edge id=":v130_165_8" function="internal">
        <lane id=":v130_165_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="127.68,156.50 128.25,152.50"/>
    </edge>
    <edge id=":v130_165_9" function="internal">
        <lane id=":v130_165_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="131.18,173.50 131.75,177.50"/>
    </edge>
    <edge id=":v130_165_c0" function="crossing" crossingEdges="v130_165_v130_240 v130_240_v130_165">
        <lane id=":v130_165_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,175.50 126.50,175.50" outlineShape="133.60,177.50 126.40,177.50 126.25,174.75 125.83,173.50 133.50,173.50"/>
    </edge>
    <edge id=":v130_165_c1" function="crossing" crossingEdges="v130_165_v130_110 v130_110_v130_165">
        <lane id=":v130_165_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,154.50 133.50,154.50" outlineShape="126.40,152.50 133.60,152.50 133.50,156.50 125.83,156.50 126.25,155.25"/>
    </edge>
    <edge id=":v130_165_c2" function="crossing" crossingEdges="v130_165_l165 l165_v130_165">
        <lane id=":v130_165_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="119.50,168.50 119.50,161.50" outlineShape="117.50,168.60 117.50,161.40 120.25,161.25 121.50,160.83 121.50,169.17 120.25,168.75"/>
    </edge>
    <edge id=":v130_165_w0" function="walkingarea">
        <lane id=":v130_165_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="117.50,168.50 117.50,170.50 124.50,177.50 126.50,177.50 126.25,174.75 125.50,172.50 124.25,170.75 122.50,169.50 120.25,168.75"/>
    </edge>
    <edge id=":v130_165_w1" function="walkingarea">
        <lane id=":v130_165_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="133.50,173.50 133.50,177.50 135.50,177.50 135.50,152.50 133.50,152.50 133.50,156.50"/>
    </edge>
    <edge id=":v130_165_w2" function="walkingarea">
        <lane id=":v130_165_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="126.50,152.50 124.50,152.50 117.50,159.50 117.50,161.50 120.25,161.25 122.50,160.50 124.25,159.25 125.50,157.50 126.25,155.25"/>
    </edge>
    <edge id=":v130_240_0" function="internal">
        <lane id=":v130_240_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="128.25,252.50 128.25,227.50"/>
    </edge>
    <edge id=":v130_240_1" function="internal">
        <lane id=":v130_240_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="128.25,252.50 129.11,246.49"/>
    </edge>
    <edge id=":v130_240_6" function="internal">
        <lane id=":v130_240_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="129.11,246.49 129.14,246.27 131.81,241.81 136.27,239.14 142.50,238.25"/>
    </edge>
    <edge id=":v130_240_2" function="internal">
        <lane id=":v130_240_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="142.50,241.75 137.80,242.42 134.44,244.44 132.42,247.80 131.75,252.50"/>
    </edge>
    <edge id=":v130_240_3" function="internal">
        <lane id=":v130_240_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="142.50,241.75 136.27,240.86 131.81,238.19 129.14,233.73 128.25,227.50"/>
    </edge>
    <edge id=":v130_240_4" function="internal">
        <lane id=":v130_240_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="131.75,227.50 132.42,232.20 134.44,235.56 137.80,237.58 138.50,237.68"/>
    </edge>
    <edge id=":v130_240_5" function="internal">
        <lane id=":v130_240_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="131.75,227.50 131.75,252.50"/>
    </edge>
    <edge id=":v130_240_7" function="internal">
        <lane id=":v130_240_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="138.50,237.68 142.50,238.25"/>
    </edge>
    <edge id=":v130_240_c0" function="crossing" crossingEdges="v130_240_t130 t130_v130_240">
        <lane id=":v130_240_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,250.50 126.50,250.50" outlineShape="133.60,252.50 126.40,252.50 126.50,248.50 134.17,248.50 133.75,249.75"/>
    </edge>
    <edge id=":v130_240_c1" function="crossing" crossingEdges="v130_240_v270_240 v270_240_v130_240">
        <lane id=":v130_240_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="140.50,236.50 140.50,243.50" outlineShape="142.50,236.40 142.50,243.60 139.75,243.75 138.50,244.17 138.50,235.83 139.75,236.25"/>
    </edge>
    <edge id=":v130_240_c2" function="crossing" crossingEdges="v130_240_v130_165 v130_165_v130_240">
        <lane id=":v130_240_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,229.50 133.50,229.50" outlineShape="126.40,227.50 133.60,227.50 133.75,230.25 134.17,231.50 126.50,231.50"/>
    </edge>
    <edge id=":v130_240_w0" function="walkingarea">
        <lane id=":v130_240_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="126.50,231.50 126.50,227.50 124.50,227.50 124.50,252.50 126.50,252.50 126.50,248.50"/>
    </edge>
    <edge id=":v130_240_w1" function="walkingarea">
        <lane id=":v130_240_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="133.50,252.50 135.50,252.50 142.50,245.50 142.50,243.50 139.75,243.75 137.50,244.50 135.75,245.75 134.50,247.50 133.75,249.75"/>
    </edge>
    <edge id=":v130_240_w2" function="walkingarea">
        <lane id=":v130_240_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="142.50,236.50 142.50,234.50 135.50,227.50 133.50,227.50 133.75,230.25 134.50,232.50 135.75,234.25 137.50,235.50 139.75,236.25"/>
    </edge>
    <edge id=":v270_110_0" function="internal">
        <lane id=":v270_110_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="268.25,122.50 267.58,117.80 265.56,114.44 262.20,112.42 261.50,112.32"/>
    </edge>
    <edge id=":v270_110_1" function="internal">
        <lane id=":v270_110_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="268.25,122.50 268.25,97.50"/>
    </edge>
    <edge id=":v270_110_6" function="internal">
        <lane id=":v270_110_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="261.50,112.32 257.50,111.75"/>
    </edge>
    <edge id=":v270_110_2" function="internal">
        <lane id=":v270_110_2_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="271.75,97.50 271.75,122.50"/>
    </edge>
    <edge id=":v270_110_3" function="internal">
        <lane id=":v270_110_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="271.75,97.50 270.89,103.51"/>
    </edge>
    <edge id=":v270_110_7" function="internal">
        <lane id=":v270_110_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="270.89,103.51 270.86,103.73 268.19,108.19 263.73,110.86 257.50,111.75"/>
    </edge>
    <edge id=":v270_110_4" function="internal">
        <lane id=":v270_110_4_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="257.50,108.25 262.20,107.58 265.56,105.56 267.58,102.20 268.25,97.50"/>
    </edge>
    <edge id=":v270_110_5" function="internal">
        <lane id=":v270_110_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="257.50,108.25 263.73,109.14 268.19,111.81 270.86,116.27 271.75,122.50"/>
    </edge>
    <edge id=":v270_110_c0" function="crossing" crossingEdges="v270_110_v270_220 v270_220_v270_110">
        <lane id=":v270_110_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,120.50 266.50,120.50" outlineShape="273.50,122.50 266.50,122.50 266.25,119.75 265.83,118.50 273.50,118.50"/>
    </edge>
    <edge id=":v270_110_c1" function="crossing" crossingEdges="v270_110_b270 b270_v270_110">
        <lane id=":v270_110_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,99.50 273.50,99.50" outlineShape="266.50,97.50 273.50,97.50 273.50,101.50 265.83,101.50 266.25,100.25"/>
    </edge>
    <edge id=":v270_110_c2" function="crossing" crossingEdges="v270_110_v130_110 v130_110_v270_110">
        <lane id=":v270_110_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.50,113.50 259.50,106.50" outlineShape="257.50,113.60 257.50,106.40 260.25,106.25 261.50,105.83 261.50,114.17 260.25,113.75"/>
    </edge>
    <edge id=":v270_110_w0" function="walkingarea">
        <lane id=":v270_110_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="257.50,113.50 257.50,115.50 264.50,122.50 266.50,122.50 266.25,119.75 265.50,117.50 264.25,115.75 262.50,114.50 260.25,113.75"/>
    </edge>
    <edge id=":v270_110_w1" function="walkingarea">
        <lane id=":v270_110_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="273.50,118.50 273.50,122.50 275.50,122.50 275.50,97.50 273.50,97.50 273.50,101.50"/>
    </edge>
    <edge id=":v270_110_w2" function="walkingarea">
        <lane id=":v270_110_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="266.50,97.50 264.50,97.50 257.50,104.50 257.50,106.50 260.25,106.25 262.50,105.50 264.25,104.25 265.50,102.50 266.25,100.25"/>
    </edge>
    <edge id=":v270_220_0" function="internal">
        <lane id=":v270_220_0_0" index="0" disallow="pedestrian" speed="8.33" length="22.40" width="3.50" shape="268.25,229.90 268.25,207.50"/>
    </edge>
    <edge id=":v270_220_1" function="internal">
        <lane id=":v270_220_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.98" width="3.50" shape="268.25,229.90 269.11,225.00"/>
    </edge>
    <edge id=":v270_220_6" function="internal">
        <lane id=":v270_220_6_0" index="0" disallow="pedestrian" speed="8.33" length="15.95" width="3.50" shape="269.11,225.00 269.14,224.80 271.81,221.16 276.27,218.98 282.50,218.25"/>
    </edge>
    <edge id=":v270_220_2" function="internal">
        <lane id=":v270_220_2_0" index="0" disallow="pedestrian" speed="8.31" length="11.12" width="3.50" shape="282.50,221.75 277.80,222.26 274.44,223.79 272.77,225.90"/>
    </edge>
    <edge id=":v270_220_3" function="internal">
        <lane id=":v270_220_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.94" width="3.50" shape="282.50,221.75 276.27,220.86 271.81,218.19 269.14,213.73 268.82,211.50"/>
    </edge>
    <edge id=":v270_220_7" function="internal">
        <lane id=":v270_220_7_0" index="0" disallow="pedestrian" speed="8.31" length="4.18" width="3.50" shape="272.77,225.90 272.42,226.33 271.75,229.90"/>
    </edge>
    <edge id=":v270_220_8" function="internal">
        <lane id=":v270_220_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="268.82,211.50 268.25,207.50"/>
    </edge>
    <edge id=":v270_220_4" function="internal">
        <lane id=":v270_220_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="271.75,207.50 272.42,212.20 274.44,215.56 277.80,217.58 278.50,217.68"/>
    </edge>
    <edge id=":v270_220_5" function="internal">
        <lane id=":v270_220_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.40" width="3.50" shape="271.75,207.50 271.75,229.90"/>
    </edge>
    <edge id=":v270_220_9" function="internal">
        <lane id=":v270_220_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="278.50,217.68 282.50,218.25"/>
    </edge>
    <edge id=":v270_220_c0" function="crossing" crossingEdges="v270_220_v270_240 v270_240_v270_220">
        <lane id=":v270_220_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,227.90 266.50,227.90" outlineShape="273.50,229.90 266.50,229.90 266.50,225.90 274.95,225.90 274.50,226.34 273.75,227.94"/>
    </edge>
    <edge id=":v270_220_c1" function="crossing" crossingEdges="v270_220_r220 r220_v270_220">
        <lane id=":v270_220_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="280.50,216.50 280.50,223.50" outlineShape="282.50,216.40 282.50,223.60 279.75,223.68 278.50,223.97 278.50,215.83 279.75,216.25"/>
    </edge>
    <edge id=":v270_220_c2" function="crossing" crossingEdges="v270_220_v270_110 v270_110_v270_220">
        <lane id=":v270_220_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,209.50 273.50,209.50" outlineShape="266.50,207.50 273.50,207.50 273.75,210.25 274.17,211.50 266.50,211.50"/>
    </edge>
    <edge id=":v270_220_w0" function="walkingarea">
        <lane id=":v270_220_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="266.50,211.50 266.50,207.50 264.50,207.50 264.50,229.90 266.50,229.90 266.50,225.90"/>
    </edge>
    <edge id=":v270_220_w1" function="walkingarea">
        <lane id=":v270_220_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="273.50,229.90 275.50,229.90 282.50,225.50 282.50,223.50 279.75,223.68 277.50,224.21 275.75,225.10 274.50,226.34 273.75,227.94"/>
    </edge>
    <edge id=":v270_220_w2" function="walkingarea">
        <lane id=":v270_220_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="282.50,216.50 282.50,214.50 275.50,207.50 273.50,207.50 273.75,210.25 274.50,212.50 275.75,214.25 277.50,215.50 279.75,216.25"/>
    </edge>
    <edge id=":v270_240_0" function="internal">
        <lane id=":v270_240_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="268.25,252.50 267.58,247.80 265.56,244.44 262.20,242.42 261.50,242.32"/>
    </edge>
    <edge id=":v270_240_1" function="internal">
        <lane id=":v270_240_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.40" width="3.50" shape="268.25,252.50 268.25,230.10"/>
    </edge>
    <edge id=":v270_240_6" function="internal">
        <lane id=":v270_240_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="261.50,242.32 257.50,241.75"/>
    </edge>
    <edge id=":v270_240_2" function="internal">
        <lane id=":v270_240_2_0" index="0" disallow="pedestrian" speed="8.33" length="22.40" width="3.50" shape="271.75,230.10 271.75,252.50"/>
    </edge>
    <edge id=":v270_240_3" function="internal">
        <lane id=":v270_240_3_0" index="0" disallow="pedestrian" speed="8.33" length="4.98" width="3.50" shape="271.75,230.10 270.89,235.00"/>
    </edge>
    <edge id=":v270_240_7" function="internal">
        <lane id=":v270_240_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.95" width="3.50" shape="270.89,235.00 270.86,235.20 268.19,238.84 263.73,241.02 257.50,241.75"/>
    </edge>
    <edge id=":v270_240_4" function="internal">
        <lane id=":v270_240_4_0" index="0" disallow="pedestrian" speed="8.31" length="15.30" width="3.50" shape="257.50,238.25 262.20,237.74 265.56,236.21 267.58,233.67 268.25,230.10"/>
    </edge>
    <edge id=":v270_240_5" function="internal">
        <lane id=":v270_240_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="257.50,238.25 263.73,239.14 268.19,241.81 270.86,246.27 271.75,252.50"/>
    </edge>
    <edge id=":v270_240_c0" function="crossing" crossingEdges="v270_240_t270 t270_v270_240">
        <lane id=":v270_240_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,250.50 266.50,250.50" outlineShape="273.50,252.50 266.50,252.50 266.25,249.75 265.83,248.50 273.50,248.50"/>
    </edge>
    <edge id=":v270_240_c1" function="crossing" crossingEdges="v270_240_v270_220 v270_220_v270_240">
        <lane id=":v270_240_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,232.10 273.50,232.10" outlineShape="266.50,230.10 273.50,230.10 273.50,234.10 265.05,234.10 265.50,233.66 266.25,232.06"/>
    </edge>
    <edge id=":v270_240_c2" function="crossing" crossingEdges="v270_240_v130_240 v130_240_v270_240">
        <lane id=":v270_240_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.50,243.50 259.50,236.50" outlineShape="257.50,243.60 257.50,236.40 260.25,236.32 261.50,236.03 261.50,244.17 260.25,243.75"/>
    </edge>
    <edge id=":v270_240_w0" function="walkingarea">
        <lane id=":v270_240_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="257.50,243.50 257.50,245.50 264.50,252.50 266.50,252.50 266.25,249.75 265.50,247.50 264.25,245.75 262.50,244.50 260.25,243.75"/>
    </edge>
    <edge id=":v270_240_w1" function="walkingarea">
        <lane id=":v270_240_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="273.50,248.50 273.50,252.50 275.50,252.50 275.50,230.10 273.50,230.10 273.50,234.10"/>
    </edge>
    <edge id=":v270_240_w2" function="walkingarea">
        <lane id=":v270_240_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="266.50,230.10 264.50,230.10 257.50,234.50 257.50,236.50 260.25,236.32 262.50,235.79 264.25,234.90 265.50,233.66 266.25,232.06"/>
    </edge>

    <edge id="b130_b270" from="b130" to="b270" priority="2">
        <lane id="b130_b270_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="142.50,-4.50 257.50,-4.50"/>
        <lane id="b130_b270_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="142.50,-1.75 257.50,-1.75"/>
    </edge>
    <edge id="b130_c00" from="b130" to="c00" priority="2">
        <lane id="b130_c00_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="117.50,4.50 5.50,4.50"/>
        <lane id="b130_c00_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="117.50,1.75 5.50,1.75"/>
    </edge>
    <edge id="b130_v130_110" from="b130" to="v130_110" priority="2">
        <lane id="b130_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="85.00" width="2.00" shape="134.50,12.50 134.50,97.50"/>
        <lane id="b130_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="85.00" width="3.50" shape="131.75,12.50 131.75,97.50"/>
    </edge>
    <edge id="b270_b130" from="b270" to="b130" priority="2">
        <lane id="b270_b130_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="257.50,4.50 142.50,4.50"/>
        <lane id="b270_b130_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="257.50,1.75 142.50,1.75"/>
    </edge>
    <edge id="b270_c10" from="b270" to="c10" priority="2">
        <lane id="b270_c10_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="282.50,-4.50 394.50,-4.50"/>
        <lane id="b270_c10_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="282.50,-1.75 394.50,-1.75"/>
    </edge>
    <edge id="b270_v270_110" from="b270" to="v270_110" priority="2">
        <lane id="b270_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="85.00" width="2.00" shape="274.50,12.50 274.50,97.50"/>
        <lane id="b270_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="85.00" width="3.50" shape="271.75,12.50 271.75,97.50"/>
    </edge>
    <edge id="c00_b130" from="c00" to="b130" priority="2">
        <lane id="c00_b130_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="5.50,-4.50 117.50,-4.50"/>
        <lane id="c00_b130_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="5.50,-1.75 117.50,-1.75"/>
    </edge>
    <edge id="c00_l165" from="c00" to="l165" priority="2">
        <lane id="c00_l165_0" index="0" allow="pedestrian" speed="8.33" length="147.00" width="2.00" shape="4.50,5.50 4.50,152.50"/>
        <lane id="c00_l165_1" index="1" disallow="pedestrian" speed="8.33" length="147.00" width="3.50" shape="1.75,5.50 1.75,152.50"/>
    </edge>
    <edge id="c01_l165" from="c01" to="l165" priority="2">
        <lane id="c01_l165_0" index="0" allow="pedestrian" speed="8.33" length="147.00" width="2.00" shape="-4.50,324.50 -4.50,177.50"/>
        <lane id="c01_l165_1" index="1" disallow="pedestrian" speed="8.33" length="147.00" width="3.50" shape="-1.75,324.50 -1.75,177.50"/>
    </edge>
    <edge id="c01_t130" from="c01" to="t130" priority="2">
        <lane id="c01_t130_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="5.50,325.50 117.50,325.50"/>
        <lane id="c01_t130_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="5.50,328.25 117.50,328.25"/>
    </edge>
    <edge id="c10_b270" from="c10" to="b270" priority="2">
        <lane id="c10_b270_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="394.50,4.50 282.50,4.50"/>
        <lane id="c10_b270_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="394.50,1.75 282.50,1.75"/>
    </edge>
    <edge id="c10_r220" from="c10" to="r220" priority="2">
        <lane id="c10_r220_0" index="0" allow="pedestrian" speed="8.33" length="202.00" width="2.00" shape="404.50,5.50 404.50,207.50"/>
        <lane id="c10_r220_1" index="1" disallow="pedestrian" speed="8.33" length="202.00" width="3.50" shape="401.75,5.50 401.75,207.50"/>
    </edge>
    <edge id="c11_r220" from="c11" to="r220" priority="2">
        <lane id="c11_r220_0" index="0" allow="pedestrian" speed="8.33" length="92.00" width="2.00" shape="395.50,324.50 395.50,232.50"/>
        <lane id="c11_r220_1" index="1" disallow="pedestrian" speed="8.33" length="92.00" width="3.50" shape="398.25,324.50 398.25,232.50"/>
    </edge>
    <edge id="c11_t270" from="c11" to="t270" priority="2">
        <lane id="c11_t270_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="394.50,334.50 282.50,334.50"/>
        <lane id="c11_t270_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="394.50,331.75 282.50,331.75"/>
    </edge>
    <edge id="l165_c00" from="l165" to="c00" priority="2">
        <lane id="l165_c00_0" index="0" allow="pedestrian" speed="8.33" length="147.00" width="2.00" shape="-4.50,152.50 -4.50,5.50"/>
        <lane id="l165_c00_1" index="1" disallow="pedestrian" speed="8.33" length="147.00" width="3.50" shape="-1.75,152.50 -1.75,5.50"/>
    </edge>
    <edge id="l165_c01" from="l165" to="c01" priority="2">
        <lane id="l165_c01_0" index="0" allow="pedestrian" speed="8.33" length="147.00" width="2.00" shape="4.50,177.50 4.50,324.50"/>
        <lane id="l165_c01_1" index="1" disallow="pedestrian" speed="8.33" length="147.00" width="3.50" shape="1.75,177.50 1.75,324.50"/>
    </edge>
    <edge id="l165_v130_165" from="l165" to="v130_165" priority="1">
        <lane id="l165_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="12.50,160.50 117.50,160.50"/>
        <lane id="l165_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="12.50,163.25 117.50,163.25"/>
    </edge>
    <edge id="r220_c10" from="r220" to="c10" priority="2">
        <lane id="r220_c10_0" index="0" allow="pedestrian" speed="8.33" length="202.00" width="2.00" shape="395.50,207.50 395.50,5.50"/>
        <lane id="r220_c10_1" index="1" disallow="pedestrian" speed="8.33" length="202.00" width="3.50" shape="398.25,207.50 398.25,5.50"/>
    </edge>
    <edge id="r220_c11" from="r220" to="c11" priority="2">
        <lane id="r220_c11_0" index="0" allow="pedestrian" speed="8.33" length="92.00" width="2.00" shape="404.50,232.50 404.50,324.50"/>
        <lane id="r220_c11_1" index="1" disallow="pedestrian" speed="8.33" length="92.00" width="3.50" shape="401.75,232.50 401.75,324.50"/>
    </edge>
    <edge id="r220_v270_220" from="r220" to="v270_220" priority="1">
        <lane id="r220_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="387.50,224.50 282.50,224.50"/>
        <lane id="r220_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="387.50,221.75 282.50,221.75"/>
    </edge>
    <edge id="t130_c01" from="t130" to="c01" priority="2">
        <lane id="t130_c01_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="117.50,334.50 5.50,334.50"/>
        <lane id="t130_c01_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="117.50,331.75 5.50,331.75"/>
    </edge>
    <edge id="t130_t270" from="t130" to="t270" priority="2">
        <lane id="t130_t270_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="142.50,325.50 257.50,325.50"/>
        <lane id="t130_t270_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="142.50,328.25 257.50,328.25"/>
    </edge>
    <edge id="t130_v130_240" from="t130" to="v130_240" priority="2">
        <lane id="t130_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="65.00" width="2.00" shape="125.50,317.50 125.50,252.50"/>
        <lane id="t130_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="65.00" width="3.50" shape="128.25,317.50 128.25,252.50"/>
    </edge>
    <edge id="t270_c11" from="t270" to="c11" priority="2">
        <lane id="t270_c11_0" index="0" allow="pedestrian" speed="8.33" length="112.00" width="2.00" shape="282.50,325.50 394.50,325.50"/>
        <lane id="t270_c11_1" index="1" disallow="pedestrian" speed="8.33" length="112.00" width="3.50" shape="282.50,328.25 394.50,328.25"/>
    </edge>
    <edge id="t270_t130" from="t270" to="t130" priority="2">
        <lane id="t270_t130_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="257.50,334.50 142.50,334.50"/>
        <lane id="t270_t130_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="257.50,331.75 142.50,331.75"/>
    </edge>
    <edge id="t270_v270_240" from="t270" to="v270_240" priority="2">
        <lane id="t270_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="65.00" width="2.00" shape="265.50,317.50 265.50,252.50"/>
        <lane id="t270_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="65.00" width="3.50" shape="268.25,317.50 268.25,252.50"/>
    </edge>
    <edge id="v130_110_b130" from="v130_110" to="b130" priority="2">
        <lane id="v130_110_b130_0" index="0" allow="pedestrian" speed="8.33" length="85.00" width="2.00" shape="125.50,97.50 125.50,12.50"/>
        <lane id="v130_110_b130_1" index="1" disallow="pedestrian" speed="8.33" length="85.00" width="3.50" shape="128.25,97.50 128.25,12.50"/>
    </edge>
    <edge id="v130_110_v130_165" from="v130_110" to="v130_165" priority="2">
        <lane id="v130_110_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="30.00" width="2.00" shape="134.50,122.50 134.50,152.50"/>
        <lane id="v130_110_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="30.00" width="3.50" shape="131.75,122.50 131.75,152.50"/>
    </edge>
    <edge id="v130_110_v270_110" from="v130_110" to="v270_110" priority="1">
        <lane id="v130_110_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="142.50,105.50 257.50,105.50"/>
        <lane id="v130_110_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="142.50,108.25 257.50,108.25"/>
    </edge>
    <edge id="v130_165_l165" from="v130_165" to="l165" priority="1">
        <lane id="v130_165_l165_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="117.50,169.50 12.50,169.50"/>
        <lane id="v130_165_l165_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="117.50,166.75 12.50,166.75"/>
    </edge>
    <edge id="v130_165_v130_110" from="v130_165" to="v130_110" priority="2">
        <lane id="v130_165_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="30.00" width="2.00" shape="125.50,152.50 125.50,122.50"/>
        <lane id="v130_165_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="30.00" width="3.50" shape="128.25,152.50 128.25,122.50"/>
    </edge>
    <edge id="v130_165_v130_240" from="v130_165" to="v130_240" priority="2">
        <lane id="v130_165_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="50.00" width="2.00" shape="134.50,177.50 134.50,227.50"/>
        <lane id="v130_165_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="50.00" width="3.50" shape="131.75,177.50 131.75,227.50"/>
    </edge>
    <edge id="v130_240_t130" from="v130_240" to="t130" priority="2">
        <lane id="v130_240_t130_0" index="0" allow="pedestrian" speed="8.33" length="65.00" width="2.00" shape="134.50,252.50 134.50,317.50"/>
        <lane id="v130_240_t130_1" index="1" disallow="pedestrian" speed="8.33" length="65.00" width="3.50" shape="131.75,252.50 131.75,317.50"/>
    </edge>
    <edge id="v130_240_v130_165" from="v130_240" to="v130_165" priority="2">
        <lane id="v130_240_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="50.00" width="2.00" shape="125.50,227.50 125.50,177.50"/>
        <lane id="v130_240_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="50.00" width="3.50" shape="128.25,227.50 128.25,177.50"/>
    </edge>
    <edge id="v130_240_v270_240" from="v130_240" to="v270_240" priority="1">
        <lane id="v130_240_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="142.50,235.50 257.50,235.50"/>
        <lane id="v130_240_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="142.50,238.25 257.50,238.25"/>
    </edge>
    <edge id="v270_110_b270" from="v270_110" to="b270" priority="2">
        <lane id="v270_110_b270_0" index="0" allow="pedestrian" speed="8.33" length="85.00" width="2.00" shape="265.50,97.50 265.50,12.50"/>
        <lane id="v270_110_b270_1" index="1" disallow="pedestrian" speed="8.33" length="85.00" width="3.50" shape="268.25,97.50 268.25,12.50"/>
    </edge>
    <edge id="v270_110_v130_110" from="v270_110" to="v130_110" priority="1">
        <lane id="v270_110_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="257.50,114.50 142.50,114.50"/>
        <lane id="v270_110_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="257.50,111.75 142.50,111.75"/>
    </edge>
    <edge id="v270_110_v270_220" from="v270_110" to="v270_220" priority="2">
        <lane id="v270_110_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="85.00" width="2.00" shape="274.50,122.50 274.50,207.50"/>
        <lane id="v270_110_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="85.00" width="3.50" shape="271.75,122.50 271.75,207.50"/>
    </edge>
    <edge id="v270_220_r220" from="v270_220" to="r220" priority="1">
        <lane id="v270_220_r220_0" index="0" allow="pedestrian" speed="8.33" length="105.00" width="2.00" shape="282.50,215.50 387.50,215.50"/>
        <lane id="v270_220_r220_1" index="1" disallow="pedestrian" speed="8.33" length="105.00" width="3.50" shape="282.50,218.25 387.50,218.25"/>
    </edge>
    <edge id="v270_220_v270_110" from="v270_220" to="v270_110" priority="2">
        <lane id="v270_220_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="85.00" width="2.00" shape="265.50,207.50 265.50,122.50"/>
        <lane id="v270_220_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="85.00" width="3.50" shape="268.25,207.50 268.25,122.50"/>
    </edge>
    <edge id="v270_220_v270_240" from="v270_220" to="v270_240" priority="2">
        <lane id="v270_220_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="274.50,229.90 274.50,230.10"/>
        <lane id="v270_220_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" width="3.50" shape="271.75,229.90 271.75,230.10"/>
    </edge>
    <edge id="v270_240_t270" from="v270_240" to="t270" priority="2">
        <lane id="v270_240_t270_0" index="0" allow="pedestrian" speed="8.33" length="65.00" width="2.00" shape="274.50,252.50 274.50,317.50"/>
        <lane id="v270_240_t270_1" index="1" disallow="pedestrian" speed="8.33" length="65.00" width="3.50" shape="271.75,252.50 271.75,317.50"/>
    </edge>
    <edge id="v270_240_v130_240" from="v270_240" to="v130_240" priority="1">
        <lane id="v270_240_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="115.00" width="2.00" shape="257.50,244.50 142.50,244.50"/>
        <lane id="v270_240_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="115.00" width="3.50" shape="257.50,241.75 142.50,241.75"/>
    </edge>
    <edge id="v270_240_v270_220" from="v270_240" to="v270_220" priority="2">
        <lane id="v270_240_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="265.50,230.10 265.50,229.90"/>
        <lane id="v270_240_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" width="3.50" shape="268.25,230.10 268.25,229.90"/>
    </edge>

    <tlLogic id="v130_165" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrrggGGr"/>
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

    <junction id="b130" type="priority" x="130.00" y="0.00" incLanes="v130_110_b130_0 v130_110_b130_1 b270_b130_0 b270_b130_1 c00_b130_0 c00_b130_1 :b130_w1_0 :b130_w2_0 :b130_w0_0" intLanes=":b130_0_0 :b130_1_0 :b130_6_0 :b130_3_0 :b130_4_0 :b130_7_0 :b130_c0_0 :b130_c1_0 :b130_c2_0" shape="124.50,12.50 135.50,12.50 135.69,10.36 136.28,8.61 137.25,7.25 138.61,6.28 140.36,5.69 142.50,5.50 142.50,-5.50 117.50,-5.50 117.50,5.50 119.64,5.69 121.39,6.28 122.75,7.25 123.72,8.61 124.31,10.36" radius="7.00">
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
    <junction id="b270" type="priority" x="270.00" y="0.00" incLanes="v270_110_b270_0 v270_110_b270_1 c10_b270_0 c10_b270_1 b130_b270_0 b130_b270_1 :b270_w1_0 :b270_w2_0 :b270_w0_0" intLanes=":b270_0_0 :b270_1_0 :b270_6_0 :b270_3_0 :b270_4_0 :b270_7_0 :b270_c0_0 :b270_c1_0 :b270_c2_0" shape="264.50,12.50 275.50,12.50 275.69,10.36 276.28,8.61 277.25,7.25 278.61,6.28 280.36,5.69 282.50,5.50 282.50,-5.50 257.50,-5.50 257.50,5.50 259.64,5.69 261.39,6.28 262.75,7.25 263.72,8.61 264.31,10.36" radius="7.00">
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
    <junction id="c00" type="priority" x="0.00" y="0.00" incLanes="l165_c00_0 l165_c00_1 b130_c00_0 b130_c00_1 :c00_w1_0" intLanes=":c00_0_0 :c00_1_0 :c00_c0_0" shape="-5.50,5.50 5.50,5.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c01" type="priority" x="0.00" y="330.00" incLanes="t130_c01_0 t130_c01_1 l165_c01_0 l165_c01_1 :c01_w1_0" intLanes=":c01_0_0 :c01_1_0 :c01_c0_0" shape="5.50,335.50 5.50,324.50 -5.50,324.50 -5.19,327.86 -4.28,330.61 -2.75,332.75 -0.61,334.28 2.14,335.19" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c10" type="priority" x="400.00" y="0.00" incLanes="r220_c10_0 r220_c10_1 b270_c10_0 b270_c10_1 :c10_w1_0" intLanes=":c10_0_0 :c10_1_0 :c10_c0_0" shape="394.50,5.50 405.50,5.50 405.19,2.14 404.28,-0.61 402.75,-2.75 400.61,-4.28 397.86,-5.19 394.50,-5.50" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c11" type="priority" x="400.00" y="330.00" incLanes="r220_c11_0 r220_c11_1 t270_c11_0 t270_c11_1 :c11_w1_0" intLanes=":c11_0_0 :c11_1_0 :c11_c0_0" shape="405.50,324.50 394.50,324.50 394.50,335.50 397.86,335.19 400.61,334.28 402.75,332.75 404.28,330.61 405.19,327.86" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="l165" type="priority" x="0.00" y="165.00" incLanes="c01_l165_0 c01_l165_1 v130_165_l165_0 v130_165_l165_1 c00_l165_0 c00_l165_1 :l165_w1_0 :l165_w2_0 :l165_w0_0" intLanes=":l165_0_0 :l165_6_0 :l165_2_0 :l165_3_0 :l165_7_0 :l165_5_0 :l165_c0_0 :l165_c1_0 :l165_c2_0" shape="-5.50,177.50 5.50,177.50 5.69,175.36 6.28,173.61 7.25,172.25 8.61,171.28 10.36,170.69 12.50,170.50 12.50,159.50 10.36,159.31 8.61,158.72 7.25,157.75 6.28,156.39 5.69,154.64 5.50,152.50 -5.50,152.50" radius="7.00">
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
    <junction id="r220" type="priority" x="400.00" y="220.00" incLanes="c11_r220_0 c11_r220_1 c10_r220_0 c10_r220_1 v270_220_r220_0 v270_220_r220_1 :r220_w1_0 :r220_w2_0 :r220_w0_0" intLanes=":r220_6_0 :r220_1_0 :r220_2_0 :r220_7_0 :r220_4_0 :r220_5_0 :r220_c0_0 :r220_c1_0 :r220_c2_0" shape="394.50,232.50 405.50,232.50 405.50,207.50 394.50,207.50 394.31,209.64 393.72,211.39 392.75,212.75 391.39,213.72 389.64,214.31 387.50,214.50 387.50,225.50 389.64,225.69 391.39,226.28 392.75,227.25 393.72,228.61 394.31,230.36" radius="7.00">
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
    <junction id="t130" type="priority" x="130.00" y="330.00" incLanes="t270_t130_0 t270_t130_1 v130_240_t130_0 v130_240_t130_1 c01_t130_0 c01_t130_1 :t130_w1_0 :t130_w2_0 :t130_w0_0" intLanes=":t130_0_0 :t130_6_0 :t130_2_0 :t130_3_0 :t130_7_0 :t130_5_0 :t130_c0_0 :t130_c1_0 :t130_c2_0" shape="142.50,335.50 142.50,324.50 140.36,324.31 138.61,323.72 137.25,322.75 136.28,321.39 135.69,319.64 135.50,317.50 124.50,317.50 124.31,319.64 123.72,321.39 122.75,322.75 121.39,323.72 119.64,324.31 117.50,324.50 117.50,335.50" radius="7.00">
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
    <junction id="t270" type="priority" x="270.00" y="330.00" incLanes="c11_t270_0 c11_t270_1 v270_240_t270_0 v270_240_t270_1 t130_t270_0 t130_t270_1 :t270_w1_0 :t270_w2_0 :t270_w0_0" intLanes=":t270_0_0 :t270_6_0 :t270_2_0 :t270_3_0 :t270_7_0 :t270_5_0 :t270_c0_0 :t270_c1_0 :t270_c2_0" shape="282.50,335.50 282.50,324.50 280.36,324.31 278.61,323.72 277.25,322.75 276.28,321.39 275.69,319.64 275.50,317.50 264.50,317.50 264.31,319.64 263.72,321.39 262.75,322.75 261.39,323.72 259.64,324.31 257.50,324.50 257.50,335.50" radius="7.00">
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
    <junction id="v130_110" type="priority" x="130.00" y="110.00" incLanes="v130_165_v130_110_0 v130_165_v130_110_1 v270_110_v130_110_0 v270_110_v130_110_1 b130_v130_110_0 b130_v130_110_1 :v130_110_w1_0 :v130_110_w2_0 :v130_110_w0_0" intLanes=":v130_110_0_0 :v130_110_6_0 :v130_110_2_0 :v130_110_3_0 :v130_110_7_0 :v130_110_5_0 :v130_110_c0_0 :v130_110_c1_0 :v130_110_c2_0" shape="124.50,122.50 135.50,122.50 135.69,120.36 136.28,118.61 137.25,117.25 138.61,116.28 140.36,115.69 142.50,115.50 142.50,104.50 140.36,104.31 138.61,103.72 137.25,102.75 136.28,101.39 135.69,99.64 135.50,97.50 124.50,97.50" radius="7.00">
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
    <junction id="v130_165" type="traffic_light" x="130.00" y="165.00" incLanes="v130_240_v130_165_0 v130_240_v130_165_1 v130_110_v130_165_0 v130_110_v130_165_1 l165_v130_165_0 l165_v130_165_1 :v130_165_w1_0 :v130_165_w2_0 :v130_165_w0_0" intLanes=":v130_165_6_0 :v130_165_1_0 :v130_165_2_0 :v130_165_7_0 :v130_165_8_0 :v130_165_9_0 :v130_165_c0_0 :v130_165_c1_0 :v130_165_c2_0" shape="124.50,177.50 135.50,177.50 135.50,152.50 124.50,152.50 124.31,154.64 123.72,156.39 122.75,157.75 121.39,158.72 119.64,159.31 117.50,159.50 117.50,170.50 119.64,170.69 121.39,171.28 122.75,172.25 123.72,173.61 124.31,175.36" radius="7.00">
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
    <junction id="v130_240" type="priority" x="130.00" y="240.00" incLanes="t130_v130_240_0 t130_v130_240_1 v270_240_v130_240_0 v270_240_v130_240_1 v130_165_v130_240_0 v130_165_v130_240_1 :v130_240_w1_0 :v130_240_w2_0 :v130_240_w0_0" intLanes=":v130_240_0_0 :v130_240_6_0 :v130_240_2_0 :v130_240_3_0 :v130_240_7_0 :v130_240_5_0 :v130_240_c0_0 :v130_240_c1_0 :v130_240_c2_0" shape="124.50,252.50 135.50,252.50 135.69,250.36 136.28,248.61 137.25,247.25 138.61,246.28 140.36,245.69 142.50,245.50 142.50,234.50 140.36,234.31 138.61,233.72 137.25,232.75 136.28,231.39 135.69,229.64 135.50,227.50 124.50,227.50" radius="7.00">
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
    <junction id="v270_110" type="priority" x="270.00" y="110.00" incLanes="v270_220_v270_110_0 v270_220_v270_110_1 b270_v270_110_0 b270_v270_110_1 v130_110_v270_110_0 v130_110_v270_110_1 :v270_110_w1_0 :v270_110_w2_0 :v270_110_w0_0" intLanes=":v270_110_6_0 :v270_110_1_0 :v270_110_2_0 :v270_110_7_0 :v270_110_4_0 :v270_110_5_0 :v270_110_c0_0 :v270_110_c1_0 :v270_110_c2_0" shape="264.50,122.50 275.50,122.50 275.50,97.50 264.50,97.50 264.31,99.64 263.72,101.39 262.75,102.75 261.39,103.72 259.64,104.31 257.50,104.50 257.50,115.50 259.64,115.69 261.39,116.28 262.75,117.25 263.72,118.61 264.31,120.36" radius="7.00">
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
    <junction id="v270_220" type="traffic_light" x="270.00" y="220.00" incLanes="v270_240_v270_220_0 v270_240_v270_220_1 r220_v270_220_0 r220_v270_220_1 v270_110_v270_220_0 v270_110_v270_220_1 :v270_220_w1_0 :v270_220_w2_0 :v270_220_w0_0" intLanes=":v270_220_0_0 :v270_220_6_0 :v270_220_7_0 :v270_220_8_0 :v270_220_9_0 :v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0 :v270_220_c2_0" shape="264.50,232.50 275.50,232.50 275.69,230.36 276.28,228.61 277.25,227.25 278.61,226.28 280.36,225.69 282.50,225.50 282.50,214.50 280.36,214.31 278.61,213.72 277.25,212.75 276.28,211.39 275.69,209.64 275.50,207.50 264.50,207.50" radius="7.00">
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
    <junction id="v270_240" type="priority" x="270.00" y="240.00" incLanes="t270_v270_240_0 t270_v270_240_1 v270_220_v270_240_0 v270_220_v270_240_1 v130_240_v270_240_0 v130_240_v270_240_1 :v270_240_w1_0 :v270_240_w2_0 :v270_240_w0_0" intLanes=":v270_240_6_0 :v270_240_1_0 :v270_240_2_0 :v270_240_7_0 :v270_240_4_0 :v270_240_5_0 :v270_240_c0_0 :v270_240_c1_0 :v270_240_c2_0" shape="264.50,252.50 275.50,252.50 275.50,227.50 264.50,227.50 264.31,229.64 263.72,231.39 262.75,232.75 261.39,233.72 259.64,234.31 257.50,234.50 257.50,245.50 259.64,245.69 261.39,246.28 262.75,247.25 263.72,248.61 264.31,250.36" radius="7.00">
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

    <junction id=":b130_6_0" type="internal" x="132.32" y="8.50" incLanes=":b130_2_0" intLanes=":b130_5_0 :b130_c0_0 :b130_c1_0"/>
    <junction id=":b130_7_0" type="internal" x="123.51" y="-0.89" incLanes=":b130_5_0 b270_b130_1" intLanes=":b130_1_0 :b130_2_0 :b130_3_0 :b130_c0_0 :b130_c2_0"/>
    <junction id=":b270_6_0" type="internal" x="272.32" y="8.50" incLanes=":b270_2_0" intLanes=":b270_5_0 :b270_c0_0 :b270_c1_0"/>
    <junction id=":b270_7_0" type="internal" x="263.51" y="-0.89" incLanes=":b270_5_0 c10_b270_1" intLanes=":b270_1_0 :b270_2_0 :b270_3_0 :b270_c0_0 :b270_c2_0"/>
    <junction id=":l165_6_0" type="internal" x="-0.89" y="171.49" incLanes=":l165_1_0 c00_l165_1" intLanes=":l165_3_0 :l165_4_0 :l165_5_0 :l165_c0_0 :l165_c1_0"/>
    <junction id=":l165_7_0" type="internal" x="8.50" y="162.68" incLanes=":l165_4_0" intLanes=":l165_1_0 :l165_c1_0 :l165_c2_0"/>
    <junction id=":r220_6_0" type="internal" x="391.50" y="222.32" incLanes=":r220_0_0" intLanes=":r220_3_0 :r220_c0_0 :r220_c2_0"/>
    <junction id=":r220_7_0" type="internal" x="400.89" y="213.51" incLanes=":r220_3_0 c11_r220_1" intLanes=":r220_0_0 :r220_1_0 :r220_5_0 :r220_c1_0 :r220_c2_0"/>
    <junction id=":t130_6_0" type="internal" x="136.49" y="330.89" incLanes=":t130_1_0 c01_t130_1" intLanes=":t130_3_0 :t130_4_0 :t130_5_0 :t130_c0_0 :t130_c1_0"/>
    <junction id=":t130_7_0" type="internal" x="127.68" y="321.50" incLanes=":t130_4_0" intLanes=":t130_1_0 :t130_c1_0 :t130_c2_0"/>
    <junction id=":t270_6_0" type="internal" x="276.49" y="330.89" incLanes=":t270_1_0 t130_t270_1" intLanes=":t270_3_0 :t270_4_0 :t270_5_0 :t270_c0_0 :t270_c1_0"/>
    <junction id=":t270_7_0" type="internal" x="267.68" y="321.50" incLanes=":t270_4_0" intLanes=":t270_1_0 :t270_c1_0 :t270_c2_0"/>
    <junction id=":v130_110_6_0" type="internal" x="129.11" y="116.49" incLanes=":v130_110_1_0 b130_v130_110_1" intLanes=":v130_110_3_0 :v130_110_4_0 :v130_110_5_0 :v130_110_c0_0 :v130_110_c1_0"/>
    <junction id=":v130_110_7_0" type="internal" x="138.50" y="107.68" incLanes=":v130_110_4_0" intLanes=":v130_110_1_0 :v130_110_c1_0 :v130_110_c2_0"/>
    <junction id=":v130_165_6_0" type="internal" x="121.50" y="167.32" incLanes=":v130_165_0_0" intLanes=":v130_165_3_0 :v130_165_c0_0 :v130_165_c2_0"/>
    <junction id=":v130_165_7_0" type="internal" x="130.89" y="158.51" incLanes=":v130_165_3_0 v130_240_v130_165_1" intLanes=":v130_165_0_0 :v130_165_1_0 :v130_165_5_0 :v130_165_c1_0 :v130_165_c2_0"/>
    <junction id=":v130_165_8_0" type="internal" x="127.68" y="156.50" incLanes=":v130_165_4_0" intLanes=":v130_165_1_0 :v130_165_c1_0 :v130_165_c2_0"/>
    <junction id=":v130_165_9_0" type="internal" x="131.18" y="173.50" incLanes=":v130_165_5_0" intLanes=":v130_165_1_0 :v130_165_2_0 :v130_165_3_0 :v130_165_c0_0 :v130_165_c2_0"/>
    <junction id=":v130_240_6_0" type="internal" x="129.11" y="246.49" incLanes=":v130_240_1_0 v130_165_v130_240_1" intLanes=":v130_240_3_0 :v130_240_4_0 :v130_240_5_0 :v130_240_c0_0 :v130_240_c1_0"/>
    <junction id=":v130_240_7_0" type="internal" x="138.50" y="237.68" incLanes=":v130_240_4_0" intLanes=":v130_240_1_0 :v130_240_c1_0 :v130_240_c2_0"/>
    <junction id=":v270_110_6_0" type="internal" x="261.50" y="112.32" incLanes=":v270_110_0_0" intLanes=":v270_110_3_0 :v270_110_c0_0 :v270_110_c2_0"/>
    <junction id=":v270_110_7_0" type="internal" x="270.89" y="103.51" incLanes=":v270_110_3_0 v270_220_v270_110_1" intLanes=":v270_110_0_0 :v270_110_1_0 :v270_110_5_0 :v270_110_c1_0 :v270_110_c2_0"/>
    <junction id=":v270_220_6_0" type="internal" x="269.11" y="225.00" incLanes=":v270_220_1_0 v270_110_v270_220_1" intLanes=":v270_220_3_0 :v270_220_4_0 :v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0"/>
    <junction id=":v270_220_7_0" type="internal" x="272.77" y="225.90" incLanes=":v270_220_2_0" intLanes=":v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0"/>
    <junction id=":v270_220_8_0" type="internal" x="268.82" y="211.50" incLanes=":v270_220_3_0" intLanes=":v270_220_0_0 :v270_220_1_0 :v270_220_5_0 :v270_220_c1_0 :v270_220_c2_0"/>
    <junction id=":v270_220_9_0" type="internal" x="278.50" y="217.68" incLanes=":v270_220_4_0" intLanes=":v270_220_1_0 :v270_220_c1_0 :v270_220_c2_0"/>
    <junction id=":v270_240_6_0" type="internal" x="261.50" y="242.32" incLanes=":v270_240_0_0" intLanes=":v270_240_3_0 :v270_240_c0_0 :v270_240_c2_0"/>
    <junction id=":v270_240_7_0" type="internal" x="270.89" y="235.00" incLanes=":v270_240_3_0 t270_v270_240_1" intLanes=":v270_240_0_0 :v270_240_1_0 :v270_240_5_0 :v270_240_c1_0 :v270_240_c2_0"/>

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
