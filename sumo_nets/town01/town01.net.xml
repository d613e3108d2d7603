<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,330.00" origBoundary="0.00,0.00,400.00,330.00" projParameter="!"/>

    <edge id=":b130_0" function="internal">
        <lane id=":b130_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="128.25,14.50 127.45,8.92 125.06,4.94 121.08,2.55 119.50,2.32"/>
    </edge>
    <edge id=":b130_1" function="internal">
        <lane id=":b130_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="128.25,14.50 129.27,7.39 132.31,2.31 137.39,-0.73 140.50,-1.18"/>
    </edge>
    <edge id=":b130_6" function="internal">
        <lane id=":b130_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="119.50,2.32 115.50,1.75"/>
    </edge>
    <edge id=":b130_7" function="internal">
        <lane id=":b130_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="140.50,-1.18 144.50,-1.75"/>
    </edge>
    <edge id=":b130_2" function="internal">
        <lane id=":b130_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="144.50,1.75 138.92,2.55 134.94,4.94 132.55,8.92 132.32,10.50"/>
    </edge>
    <edge id=":b130_3" function="internal">
        <lane id=":b130_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="144.50,1.75 115.50,1.75"/>
    </edge>
    <edge id=":b130_8" function="internal">
        <lane id=":b130_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="132.32,10.50 131.75,14.50"/>
    </edge>
    <edge id=":b130_4" function="internal">
        <lane id=":b130_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="115.50,-1.75 144.50,-1.75"/>
    </edge>
    <edge id=":b130_5" function="internal">
        <lane id=":b130_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="115.50,-1.75 121.51,-0.89"/>
    </edge>
    <edge id=":b130_9" function="internal">
        <lane id=":b130_9_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="121.51,-0.89 122.61,-0.73 127.69,2.31 130.73,7.39 131.75,14.50"/>
    </edge>
    <edge id=":b130_c0" function="crossing" crossingEdges="b130_v130_110 v130_110_b130">
        <lane id=":b130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,12.50 126.50,12.50" outlineShape="133.60,14.50 126.40,14.50 126.19,11.14 125.98,10.50 134.02,10.50 133.81,11.14"/>
    </edge>
    <edge id=":b130_c1" function="crossing" crossingEdges="b130_b270 b270_b130">
        <lane id=":b130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,-3.50 142.50,3.50" outlineShape="144.50,-3.50 144.50,3.60 144.50,3.50 141.14,3.81 140.50,4.02 140.50,-3.50"/>
    </edge>
    <edge id=":b130_c2" function="crossing" crossingEdges="b130_c00 c00_b130">
        <lane id=":b130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="117.50,3.50 117.50,-3.50" outlineShape="115.50,3.50 115.50,-3.50 119.50,-3.50 119.50,4.02 118.86,3.81"/>
    </edge>
    <edge id=":b130_w0" function="walkingarea">
        <lane id=":b130_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="115.50,3.50 115.50,5.50 124.50,14.50 126.50,14.50 126.19,11.14 125.28,8.39 123.75,6.25 121.61,4.72 118.86,3.81"/>
    </edge>
    <edge id=":b130_w1" function="walkingarea">
        <lane id=":b130_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="133.50,14.50 135.50,14.50 144.50,5.50 144.50,3.50 141.14,3.81 138.39,4.72 136.25,6.25 134.72,8.39 133.81,11.14"/>
    </edge>
    <edge id=":b130_w2" function="walkingarea">
        <lane id=":b130_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="140.50,-3.50 144.50,-3.50 144.50,-5.50 115.50,-5.50 115.50,-3.50 119.50,-3.50"/>
    </edge>
    <edge id=":b270_0" function="internal">
        <lane id=":b270_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="268.25,14.50 267.45,8.92 265.06,4.94 261.08,2.55 259.50,2.32"/>
    </edge>
    <edge id=":b270_1" function="internal">
        <lane id=":b270_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="268.25,14.50 269.27,7.39 272.31,2.31 277.39,-0.73 280.50,-1.18"/>
    </edge>
    <edge id=":b270_6" function="internal">
        <lane id=":b270_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="259.50,2.32 255.50,1.75"/>
    </edge>
    <edge id=":b270_7" function="internal">
        <lane id=":b270_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="280.50,-1.18 284.50,-1.75"/>
    </edge>
    <edge id=":b270_2" function="internal">
        <lane id=":b270_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="284.50,1.75 278.92,2.55 274.94,4.94 272.55,8.92 272.32,10.50"/>
    </edge>
    <edge id=":b270_3" function="internal">
        <lane id=":b270_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="284.50,1.75 255.50,1.75"/>
    </edge>
    <edge id=":b270_8" function="internal">
        <lane id=":b270_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="272.32,10.50 271.75,14.50"/>
    </edge>
    <edge id=":b270_4" function="internal">
        <lane id=":b270_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="255.50,-1.75 284.50,-1.75"/>
    </edge>
    <edge id=":b270_5" function="internal">
        <lane id=":b270_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="255.50,-1.75 261.51,-0.89"/>
    </edge>
    <edge id=":b270_9" function="internal">
        <lane id=":b270_9_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="261.51,-0.89 262.61,-0.73 267.69,2.31 270.73,7.39 271.75,14.50"/>
    </edge>
    <edge id=":b270_c0" function="crossing" crossingEdges="b270_v270_110 v270_110_b270">
        <lane id=":b270_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,12.50 266.50,12.50" outlineShape="273.50,14.50 266.50,14.50 266.19,11.14 265.98,10.50 274.02,10.50 273.81,11.14"/>
    </edge>
    <edge id=":b270_c1" function="crossing" crossingEdges="b270_c10 c10_b270">
        <lane id=":b270_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="282.50,-3.50 282.50,3.50" outlineShape="284.50,-3.50 284.50,3.60 284.50,3.50 281.14,3.81 280.50,4.02 280.50,-3.50"/>
    </edge>
    <edge id=":b270_c2" function="crossing" crossingEdges="b270_b130 b130_b270">
        <lane id=":b270_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="257.50,3.50 257.50,-3.50" outlineShape="255.50,3.50 255.50,-3.50 259.50,-3.50 259.50,4.02 258.86,3.81"/>
    </edge>
    <edge id=":b270_w0" function="walkingarea">
        <lane id=":b270_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="255.50,3.50 255.50,5.50 264.50,14.50 266.50,14.50 266.19,11.14 265.28,8.39 263.75,6.25 261.61,4.72 258.86,3.81"/>
    </edge>
    <edge id=":b270_w1" function="walkingarea">
        <lane id=":b270_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="273.50,14.50 275.50,14.50 284.50,5.50 284.50,3.50 281.14,3.81 278.39,4.72 276.25,6.25 274.72,8.39 273.81,11.14"/>
    </edge>
    <edge id=":b270_w2" function="walkingarea">
        <lane id=":b270_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="280.50,-3.50 284.50,-3.50 284.50,-5.50 255.50,-5.50 255.50,-3.50 259.50,-3.50"/>
    </edge>
    <edge id=":c00.b130_0" function="internal">
        <lane id=":c00.b130_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="14.27,1.75 14.16,1.75 14.09,1.75 14.01,1.76 13.90,1.77"/>
    </edge>
    <edge id=":c00.b130_1" function="internal">
        <lane id=":c00.b130_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="13.56,-1.71 13.77,-1.74 13.91,-1.75 14.06,-1.75 14.27,-1.75"/>
    </edge>
    <edge id=":c00.b130_c0" function="crossing" crossingEdges="c00_b130 b130_c00">
        <lane id=":c00.b130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="12.27,-3.50 12.27,3.50" outlineShape="14.27,-3.50 14.27,3.50 14.23,5.11 14.27,5.50 14.27,3.50 10.27,3.50 10.27,-3.50 13.19,-5.45 13.39,-3.46 13.57,-3.47 13.71,-3.49 13.83,-3.49 13.94,-3.50 14.08,-3.50"/>
    </edge>
    <edge id=":c00.b130_w0" function="walkingarea">
        <lane id=":c00.b130_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="14.07,3.51 14.27,5.50 14.27,3.50 14.23,3.50 14.20,3.50 14.17,3.50 14.15,3.50 14.12,3.51"/>
    </edge>
    <edge id=":c00.b130_w1" function="walkingarea">
        <lane id=":c00.b130_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="14.27,-3.50 14.27,-5.50 14.04,-5.50 13.87,-5.50 13.73,-5.49 13.59,-5.48 13.42,-5.47 13.19,-5.45 13.39,-3.46 13.57,-3.47 13.71,-3.49 13.83,-3.49 13.94,-3.50 14.08,-3.50"/>
    </edge>
    <edge id=":c00.l165_0" function="internal">
        <lane id=":c00.l165_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="-1.75,14.27 -1.75,14.06 -1.75,13.91 -1.74,13.77 -1.71,13.56"/>
    </edge>
    <edge id=":c00.l165_1" function="internal">
        <lane id=":c00.l165_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="1.77,13.90 1.76,14.01 1.75,14.09 1.75,14.16 1.75,14.27"/>
    </edge>
    <edge id=":c00.l165_c0" function="crossing" crossingEdges="c00_l165 l165_c00">
        <lane id=":c00.l165_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,12.27 -3.50,12.27" outlineShape="3.50,14.27 -3.60,14.27 -5.45,13.19 -5.47,13.42 -5.48,13.59 -5.49,13.73 -5.50,13.87 -5.50,14.04 -5.50,14.27 -3.60,14.27 -3.50,10.27 3.50,10.27 5.11,14.23 3.51,14.07"/>
    </edge>
    <edge id=":c00.l165_w0" function="walkingarea">
        <lane id=":c00.l165_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="-3.46,13.39 -5.45,13.19 -5.47,13.42 -5.48,13.59 -5.49,13.73 -5.50,13.87 -5.50,14.04 -5.50,14.27 -3.50,14.27 -3.50,14.08 -3.50,13.94 -3.49,13.83 -3.49,13.71 -3.47,13.57"/>
    </edge>
    <edge id=":c00.l165_w1" function="walkingarea">
        <lane id=":c00.l165_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="3.50,14.27 5.50,14.27 3.51,14.07 3.51,14.12 3.50,14.15 3.50,14.17 3.50,14.20 3.50,14.23"/>
    </edge>
    <edge id=":c01.l165_0" function="internal">
        <lane id=":c01.l165_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="-1.71,316.44 -1.74,316.23 -1.75,316.09 -1.75,315.94 -1.75,315.73"/>
    </edge>
    <edge id=":c01.l165_1" function="internal">
        <lane id=":c01.l165_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="1.75,315.73 1.75,315.84 1.75,315.91 1.76,315.99 1.77,316.10"/>
    </edge>
    <edge id=":c01.l165_c0" function="crossing" crossingEdges="c01.l165.t130 c01.t130.l165">
        <lane id=":c01.l165_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.31,313.94 -3.65,314.62" outlineShape="3.51,315.93 -3.56,316.62 -5.50,315.73 -5.50,315.96 -5.50,316.13 -5.49,316.27 -5.48,316.41 -5.47,316.58 -5.45,316.81 -3.46,316.61 -3.85,312.63 3.12,311.94 5.11,315.73 3.50,315.73"/>
    </edge>
    <edge id=":c01.l165_w0" function="walkingarea">
        <lane id=":c01.l165_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="-3.50,315.73 -5.50,315.73 -5.50,315.96 -5.50,316.13 -5.49,316.27 -5.48,316.41 -5.47,316.58 -5.45,316.81 -3.46,316.61 -3.47,316.43 -3.49,316.29 -3.49,316.17 -3.50,316.06 -3.50,315.92"/>
    </edge>
    <edge id=":c01.l165_w1" function="walkingarea">
        <lane id=":c01.l165_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="3.51,315.93 5.50,315.73 3.50,315.73 3.50,315.77 3.50,315.80 3.50,315.83 3.50,315.85 3.51,315.88"/>
    </edge>
    <edge id=":c01.t130_0" function="internal">
        <lane id=":c01.t130_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="14.27,331.75 14.06,331.75 13.91,331.75 13.77,331.74 13.56,331.71"/>
    </edge>
    <edge id=":c01.t130_1" function="internal">
        <lane id=":c01.t130_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="13.90,328.23 14.01,328.24 14.09,328.25 14.16,328.25 14.27,328.25"/>
    </edge>
    <edge id=":c01.t130_c0" function="crossing" crossingEdges="c01_t130 t130_c01">
        <lane id=":c01.t130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="12.27,326.50 12.27,333.50" outlineShape="14.27,326.50 14.27,333.50 13.19,335.45 13.42,335.47 13.59,335.48 13.73,335.49 13.87,335.50 14.04,335.50 14.27,335.50 14.27,333.55 10.27,333.50 10.27,326.50 14.23,324.89 14.07,326.49"/>
    </edge>
    <edge id=":c01.t130_w0" function="walkingarea">
        <lane id=":c01.t130_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="13.39,333.46 13.19,335.45 13.42,335.47 13.59,335.48 13.73,335.49 13.87,335.50 14.04,335.50 14.27,335.50 14.27,333.50 14.08,333.50 13.94,333.50 13.83,333.49 13.71,333.49 13.57,333.47"/>
    </edge>
    <edge id=":c01.t130_w1" function="walkingarea">
        <lane id=":c01.t130_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="14.27,326.50 14.27,324.50 14.07,326.49 14.12,326.49 14.15,326.50 14.17,326.50 14.20,326.50 14.23,326.50"/>
    </edge>
    <edge id=":c10.b270_0" function="internal">
        <lane id=":c10.b270_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="386.10,1.77 385.99,1.76 385.91,1.75 385.84,1.75 385.73,1.75"/>
    </edge>
    <edge id=":c10.b270_1" function="internal">
        <lane id=":c10.b270_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="385.73,-1.75 385.94,-1.75 386.09,-1.75 386.23,-1.74 386.44,-1.71"/>
    </edge>
    <edge id=":c10.b270_c0" function="crossing" crossingEdges="c10.b270.r220 c10.r220.b270">
        <lane id=":c10.b270_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="384.62,-3.65 383.94,3.31" outlineShape="386.61,-3.46 385.93,3.51 385.73,5.11 385.73,5.50 385.93,3.51 381.94,3.12 382.63,-3.85 385.73,-5.50 385.73,-3.50 385.92,-3.50 386.06,-3.50 386.17,-3.49 386.29,-3.49 386.43,-3.47"/>
    </edge>
    <edge id=":c10.b270_w0" function="walkingarea">
        <lane id=":c10.b270_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="385.73,3.50 385.73,5.50 385.93,3.51 385.88,3.51 385.85,3.50 385.83,3.50 385.80,3.50 385.77,3.50"/>
    </edge>
    <edge id=":c10.b270_w1" function="walkingarea">
        <lane id=":c10.b270_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="386.61,-3.46 386.81,-5.45 386.58,-5.47 386.41,-5.48 386.27,-5.49 386.13,-5.50 385.96,-5.50 385.73,-5.50 385.73,-3.50 385.92,-3.50 386.06,-3.50 386.17,-3.49 386.29,-3.49 386.43,-3.47"/>
    </edge>
    <edge id=":c10.r220_0" function="internal">
        <lane id=":c10.r220_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="398.25,14.27 398.25,14.16 398.25,14.09 398.24,14.01 398.23,13.90"/>
    </edge>
    <edge id=":c10.r220_1" function="internal">
        <lane id=":c10.r220_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="401.71,13.56 401.74,13.77 401.75,13.91 401.75,14.06 401.75,14.27"/>
    </edge>
    <edge id=":c10.r220_c0" function="crossing" crossingEdges="c10_r220 r220_c10">
        <lane id=":c10.r220_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,12.27 396.50,12.27" outlineShape="403.50,14.27 396.50,14.27 394.89,14.23 394.50,14.27 396.50,14.27 396.50,10.27 403.50,10.27 405.45,13.19 403.46,13.39 403.47,13.57 403.49,13.71 403.49,13.83 403.50,13.94 403.50,14.08"/>
    </edge>
    <edge id=":c10.r220_w0" function="walkingarea">
        <lane id=":c10.r220_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="396.49,14.07 394.50,14.27 396.50,14.27 396.50,14.23 396.50,14.20 396.50,14.17 396.50,14.15 396.49,14.12"/>
    </edge>
    <edge id=":c10.r220_w1" function="walkingarea">
        <lane id=":c10.r220_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="403.50,14.27 405.50,14.27 405.50,14.04 405.50,13.87 405.49,13.73 405.48,13.59 405.47,13.42 405.45,13.19 403.46,13.39 403.47,13.57 403.49,13.71 403.49,13.83 403.50,13.94 403.50,14.08"/>
    </edge>
    <edge id=":c11.r220_0" function="internal">
        <lane id=":c11.r220_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="401.75,315.73 401.75,315.94 401.75,316.09 401.74,316.23 401.71,316.44"/>
    </edge>
    <edge id=":c11.r220_1" function="internal">
        <lane id=":c11.r220_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="398.23,316.10 398.24,315.99 398.25,315.91 398.25,315.84 398.25,315.73"/>
    </edge>
    <edge id=":c11.r220_c0" function="crossing" crossingEdges="c11_r220 r220_c11">
        <lane id=":c11.r220_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,317.73 403.50,317.73" outlineShape="396.50,315.73 403.50,315.73 405.45,316.81 405.47,316.58 405.48,316.41 405.49,316.27 405.50,316.13 405.50,315.96 405.50,315.73 403.55,315.73 403.50,319.73 396.50,319.73 394.89,315.77 396.49,315.93"/>
    </edge>
    <edge id=":c11.r220_w0" function="walkingarea">
        <lane id=":c11.r220_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="403.46,316.61 405.45,316.81 405.47,316.58 405.48,316.41 405.49,316.27 405.50,316.13 405.50,315.96 405.50,315.73 403.50,315.73 403.50,315.92 403.50,316.06 403.49,316.17 403.49,316.29 403.47,316.43"/>
    </edge>
    <edge id=":c11.r220_w1" function="walkingarea">
        <lane id=":c11.r220_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="396.50,315.73 394.50,315.73 396.49,315.93 396.49,315.88 396.50,315.85 396.50,315.83 396.50,315.80 396.50,315.77"/>
    </edge>
    <edge id=":c11.t270_0" function="internal">
        <lane id=":c11.t270_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="386.44,331.71 386.23,331.74 386.09,331.75 385.94,331.75 385.73,331.75"/>
    </edge>
    <edge id=":c11.t270_1" function="internal">
        <lane id=":c11.t270_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="385.73,328.25 385.84,328.25 385.91,328.25 385.99,328.24 386.10,328.23"/>
    </edge>
    <edge id=":c11.t270_c0" function="crossing" crossingEdges="c11.t270.r220 c11.r220.t270">
        <lane id=":c11.t270_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="383.94,326.69 384.62,333.65" outlineShape="385.93,326.49 386.61,333.46 385.73,335.50 385.96,335.50 386.13,335.50 386.27,335.49 386.41,335.48 386.58,335.47 386.81,335.45 386.62,333.56 382.63,333.85 381.94,326.88 385.73,324.89 385.73,326.50"/>
    </edge>
    <edge id=":c11.t270_w0" function="walkingarea">
        <lane id=":c11.t270_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="385.73,333.50 385.73,335.50 385.96,335.50 386.13,335.50 386.27,335.49 386.41,335.48 386.58,335.47 386.81,335.45 386.61,333.46 386.43,333.47 386.29,333.49 386.17,333.49 386.06,333.50 385.92,333.50"/>
    </edge>
    <edge id=":c11.t270_w1" function="walkingarea">
        <lane id=":c11.t270_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="385.93,326.49 385.73,324.50 385.73,326.50 385.77,326.50 385.80,326.50 385.83,326.50 385.85,326.50 385.88,326.49"/>
    </edge>
    <edge id=":l165_0" function="internal">
        <lane id=":l165_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="-1.75,179.50 -1.75,150.50"/>
    </edge>
    <edge id=":l165_1" function="internal">
        <lane id=":l165_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="-1.75,179.50 -0.89,173.49"/>
    </edge>
    <edge id=":l165_6" function="internal">
        <lane id=":l165_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="-0.89,173.49 -0.73,172.39 2.31,167.31 7.39,164.27 14.50,163.25"/>
    </edge>
    <edge id=":l165_2" function="internal">
        <lane id=":l165_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="14.50,166.75 8.92,167.55 4.94,169.94 2.55,173.92 2.32,175.50"/>
    </edge>
    <edge id=":l165_3" function="internal">
        <lane id=":l165_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="14.50,166.75 7.39,165.73 2.31,162.69 -0.73,157.61 -1.18,154.50"/>
    </edge>
    <edge id=":l165_7" function="internal">
        <lane id=":l165_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="2.32,175.50 1.75,179.50"/>
    </edge>
    <edge id=":l165_8" function="internal">
        <lane id=":l165_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="-1.18,154.50 -1.75,150.50"/>
    </edge>
    <edge id=":l165_4" function="internal">
        <lane id=":l165_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="1.75,150.50 2.55,156.08 4.94,160.06 8.92,162.45 10.50,162.68"/>
    </edge>
    <edge id=":l165_5" function="internal">
        <lane id=":l165_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="1.75,150.50 1.75,179.50"/>
    </edge>
    <edge id=":l165_9" function="internal">
        <lane id=":l165_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="10.50,162.68 14.50,163.25"/>
    </edge>
    <edge id=":l165_c0" function="crossing" crossingEdges="l165_c01 c01_l165">
        <lane id=":l165_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,177.50 -3.50,177.50" outlineShape="3.50,179.50 -3.50,179.50 -3.50,175.50 4.02,175.50 3.81,176.14"/>
    </edge>
    <edge id=":l165_c1" function="crossing" crossingEdges="l165_v130_165 v130_165_l165">
        <lane id=":l165_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="12.50,161.50 12.50,168.50" outlineShape="14.50,161.40 14.50,168.60 11.14,168.81 10.50,169.02 10.50,160.98 11.14,161.19"/>
    </edge>
    <edge id=":l165_c2" function="crossing" crossingEdges="l165_c00 c00_l165">
        <lane id=":l165_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,152.50 3.50,152.50" outlineShape="-3.50,150.50 3.50,150.50 3.81,153.86 4.02,154.50 -3.50,154.50"/>
    </edge>
    <edge id=":l165_w0" function="walkingarea">
        <lane id=":l165_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="-3.50,154.50 -3.50,150.50 -5.50,150.50 -5.50,179.50 -3.50,179.50 -3.50,175.50"/>
    </edge>
    <edge id=":l165_w1" function="walkingarea">
        <lane id=":l165_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="3.50,179.50 5.50,179.50 14.50,170.50 14.50,168.50 11.14,168.81 8.39,169.72 6.25,171.25 4.72,173.39 3.81,176.14"/>
    </edge>
    <edge id=":l165_w2" function="walkingarea">
        <lane id=":l165_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="14.50,161.50 14.50,159.50 5.50,150.50 3.50,150.50 3.81,153.86 4.72,156.61 6.25,158.75 8.39,160.28 11.14,161.19"/>
    </edge>
    <edge id=":r220_0" function="internal">
        <lane id=":r220_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="398.25,234.50 397.45,228.92 395.06,224.94 391.08,222.55 389.50,222.32"/>
    </edge>
    <edge id=":r220_1" function="internal">
        <lane id=":r220_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="398.25,234.50 398.25,205.50"/>
    </edge>
    <edge id=":r220_6" function="internal">
        <lane id=":r220_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="389.50,222.32 385.50,221.75"/>
    </edge>
    <edge id=":r220_2" function="internal">
        <lane id=":r220_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="401.75,205.50 401.75,234.50"/>
    </edge>
    <edge id=":r220_3" function="internal">
        <lane id=":r220_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="401.75,205.50 400.89,211.51"/>
    </edge>
    <edge id=":r220_7" function="internal">
        <lane id=":r220_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="400.89,211.51 400.73,212.61 397.69,217.69 392.61,220.73 385.50,221.75"/>
    </edge>
    <edge id=":r220_4" function="internal">
        <lane id=":r220_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="385.50,218.25 391.08,217.45 395.06,215.06 397.45,211.08 397.68,209.50"/>
    </edge>
    <edge id=":r220_5" function="internal">
        <lane id=":r220_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="385.50,218.25 392.61,219.27 397.69,222.31 400.73,227.39 401.18,230.50"/>
    </edge>
    <edge id=":r220_8" function="internal">
        <lane id=":r220_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="397.68,209.50 398.25,205.50"/>
    </edge>
    <edge id=":r220_9" function="internal">
        <lane id=":r220_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="401.18,230.50 401.75,234.50"/>
    </edge>
    <edge id=":r220_c0" function="crossing" crossingEdges="r220_c11 c11_r220">
        <lane id=":r220_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,232.50 396.50,232.50" outlineShape="403.50,234.50 396.50,234.50 396.19,231.14 395.98,230.50 403.50,230.50"/>
    </edge>
    <edge id=":r220_c1" function="crossing" crossingEdges="r220_c10 c10_r220">
        <lane id=":r220_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,207.50 403.50,207.50" outlineShape="396.50,205.50 403.50,205.50 403.50,209.50 395.98,209.50 396.19,208.86"/>
    </edge>
    <edge id=":r220_c2" function="crossing" crossingEdges="r220_v270_220 v270_220_r220">
        <lane id=":r220_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="387.50,223.50 387.50,216.50" outlineShape="385.50,223.60 385.50,216.40 388.86,216.19 389.50,215.98 389.50,224.02 388.86,223.81"/>
    </edge>
    <edge id=":r220_w0" function="walkingarea">
        <lane id=":r220_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="385.50,223.50 385.50,225.50 394.50,234.50 396.50,234.50 396.19,231.14 395.28,228.39 393.75,226.25 391.61,224.72 388.86,223.81"/>
    </edge>
    <edge id=":r220_w1" function="walkingarea">
        <lane id=":r220_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="403.50,230.50 403.50,234.50 405.50,234.50 405.50,205.50 403.50,205.50 403.50,209.50"/>
    </edge>
    <edge id=":r220_w2" function="walkingarea">
        <lane id=":r220_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="396.50,205.50 394.50,205.50 385.50,214.50 385.50,216.50 388.86,216.19 391.61,215.28 393.75,213.75 395.28,211.61 396.19,208.86"/>
    </edge>
    <edge id=":t130_0" function="internal">
        <lane id=":t130_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="144.50,331.75 115.50,331.75"/>
    </edge>
    <edge id=":t130_1" function="internal">
        <lane id=":t130_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="144.50,331.75 138.49,330.89"/>
    </edge>
    <edge id=":t130_6" function="internal">
        <lane id=":t130_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="138.49,330.89 137.39,330.73 132.31,327.69 129.27,322.61 128.25,315.50"/>
    </edge>
    <edge id=":t130_2" function="internal">
        <lane id=":t130_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="131.75,315.50 132.55,321.08 134.94,325.06 138.92,327.45 140.50,327.68"/>
    </edge>
    <edge id=":t130_3" function="internal">
        <lane id=":t130_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="131.75,315.50 130.73,322.61 127.69,327.69 122.61,330.73 119.50,331.18"/>
    </edge>
    <edge id=":t130_7" function="internal">
        <lane id=":t130_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="140.50,327.68 144.50,328.25"/>
    </edge>
    <edge id=":t130_8" function="internal">
        <lane id=":t130_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="119.50,331.18 115.50,331.75"/>
    </edge>
    <edge id=":t130_4" function="internal">
        <lane id=":t130_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="115.50,328.25 121.08,327.45 125.06,325.06 127.45,321.08 127.68,319.50"/>
    </edge>
    <edge id=":t130_5" function="internal">
        <lane id=":t130_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="115.50,328.25 144.50,328.25"/>
    </edge>
    <edge id=":t130_9" function="internal">
        <lane id=":t130_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="127.68,319.50 128.25,315.50"/>
    </edge>
    <edge id=":t130_c0" function="crossing" crossingEdges="t130_t270 t270_t130">
        <lane id=":t130_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,326.50 142.50,333.50" outlineShape="144.50,326.50 144.50,333.50 140.50,333.50 140.50,325.98 141.14,326.19"/>
    </edge>
    <edge id=":t130_c1" function="crossing" crossingEdges="t130_v130_240 v130_240_t130">
        <lane id=":t130_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,317.50 133.50,317.50" outlineShape="126.40,315.50 133.60,315.50 133.81,318.86 134.02,319.50 125.98,319.50 126.19,318.86"/>
    </edge>
    <edge id=":t130_c2" function="crossing" crossingEdges="t130_c01 c01_t130">
        <lane id=":t130_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="117.50,333.50 117.50,326.50" outlineShape="115.50,333.50 115.50,326.50 118.86,326.19 119.50,325.98 119.50,333.50"/>
    </edge>
    <edge id=":t130_w0" function="walkingarea">
        <lane id=":t130_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="119.50,333.50 115.50,333.50 115.50,335.50 144.50,335.50 144.50,333.50 140.50,333.50"/>
    </edge>
    <edge id=":t130_w1" function="walkingarea">
        <lane id=":t130_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="144.50,326.50 144.50,324.50 135.50,315.50 133.50,315.50 133.81,318.86 134.72,321.61 136.25,323.75 138.39,325.28 141.14,326.19"/>
    </edge>
    <edge id=":t130_w2" function="walkingarea">
        <lane id=":t130_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="126.50,315.50 124.50,315.50 115.50,324.50 115.50,326.50 118.86,326.19 121.61,325.28 123.75,323.75 125.28,321.61 126.19,318.86"/>
    </edge>
    <edge id=":t270_0" function="internal">
        <lane id=":t270_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="284.50,331.75 255.50,331.75"/>
    </edge>
    <edge id=":t270_1" function="internal">
        <lane id=":t270_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="284.50,331.75 278.49,330.89"/>
    </edge>
    <edge id=":t270_6" function="internal">
        <lane id=":t270_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="278.49,330.89 277.39,330.73 272.31,327.69 269.27,322.61 268.25,315.50"/>
    </edge>
    <edge id=":t270_2" function="internal">
        <lane id=":t270_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="271.75,315.50 272.55,321.08 274.94,325.06 278.92,327.45 280.50,327.68"/>
    </edge>
    <edge id=":t270_3" function="internal">
        <lane id=":t270_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="271.75,315.50 270.73,322.61 267.69,327.69 262.61,330.73 259.50,331.18"/>
    </edge>
    <edge id=":t270_7" function="internal">
        <lane id=":t270_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="280.50,327.68 284.50,328.25"/>
    </edge>
    <edge id=":t270_8" function="internal">
        <lane id=":t270_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="259.50,331.18 255.50,331.75"/>
    </edge>
    <edge id=":t270_4" function="internal">
        <lane id=":t270_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="255.50,328.25 261.08,327.45 265.06,325.06 267.45,321.08 267.68,319.50"/>
    </edge>
    <edge id=":t270_5" function="internal">
        <lane id=":t270_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="255.50,328.25 284.50,328.25"/>
    </edge>
    <edge id=":t270_9" function="internal">
        <lane id=":t270_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="267.68,319.50 268.25,315.50"/>
    </edge>
    <edge id=":t270_c0" function="crossing" crossingEdges="t270_c11 c11_t270">
        <lane id=":t270_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="282.50,326.50 282.50,333.50" outlineShape="284.50,326.50 284.50,333.50 280.50,333.50 280.50,325.98 281.14,326.19"/>
    </edge>
    <edge id=":t270_c1" function="crossing" crossingEdges="t270_v270_240 v270_240_t270">
        <lane id=":t270_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,317.50 273.50,317.50" outlineShape="266.50,315.50 273.50,315.50 273.81,318.86 274.02,319.50 265.98,319.50 266.19,318.86"/>
    </edge>
    <edge id=":t270_c2" function="crossing" crossingEdges="t270_t130 t130_t270">
        <lane id=":t270_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="257.50,333.50 257.50,326.50" outlineShape="255.50,333.50 255.50,326.50 258.86,326.19 259.50,325.98 259.50,333.50"/>
    </edge>
    <edge id=":t270_w0" function="walkingarea">
        <lane id=":t270_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="259.50,333.50 255.50,333.50 255.50,335.50 284.50,335.50 284.50,333.50 280.50,333.50"/>
    </edge>
    <edge id=":t270_w1" function="walkingarea">
        <lane id=":t270_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="284.50,326.50 284.50,324.50 275.50,315.50 273.50,315.50 273.81,318.86 274.72,321.61 276.25,323.75 278.39,325.28 281.14,326.19"/>
    </edge>
    <edge id=":t270_w2" function="walkingarea">
        <lane id=":t270_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="266.50,315.50 264.50,315.50 255.50,324.50 255.50,326.50 258.86,326.19 261.61,325.28 263.75,323.75 265.28,321.61 266.19,318.86"/>
    </edge>
    <edge id=":v130_110_0" function="internal">
        <lane id=":v130_110_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="128.25,124.50 128.25,95.50"/>
    </edge>
    <edge id=":v130_110_1" function="internal">
        <lane id=":v130_110_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="128.25,124.50 129.11,118.49"/>
    </edge>
    <edge id=":v130_110_6" function="internal">
        <lane id=":v130_110_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="129.11,118.49 129.27,117.39 132.31,112.31 137.39,109.27 144.50,108.25"/>
    </edge>
    <edge id=":v130_110_2" function="internal">
        <lane id=":v130_110_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="144.50,111.75 138.92,112.55 134.94,114.94 132.55,118.92 131.75,124.50"/>
    </edge>
    <edge id=":v130_110_3" function="internal">
        <lane id=":v130_110_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="144.50,111.75 137.39,110.73 132.31,107.69 129.27,102.61 128.25,95.50"/>
    </edge>
    <edge id=":v130_110_4" function="internal">
        <lane id=":v130_110_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="131.75,95.50 132.55,101.08 134.94,105.06 138.92,107.45 140.50,107.68"/>
    </edge>
    <edge id=":v130_110_5" function="internal">
        <lane id=":v130_110_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="131.75,95.50 131.75,124.50"/>
    </edge>
    <edge id=":v130_110_7" function="internal">
        <lane id=":v130_110_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="140.50,107.68 144.50,108.25"/>
    </edge>
    <edge id=":v130_110_c0" function="crossing" crossingEdges="v130_110_v130_165 v130_165_v130_110">
        <lane id=":v130_110_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,122.50 126.50,122.50" outlineShape="133.60,124.50 126.40,124.50 126.50,120.50 134.02,120.50 133.81,121.14"/>
    </edge>
    <edge id=":v130_110_c1" function="crossing" crossingEdges="v130_110_v270_110 v270_110_v130_110">
        <lane id=":v130_110_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,106.50 142.50,113.50" outlineShape="144.50,106.40 144.50,113.60 141.14,113.81 140.50,114.02 140.50,105.98 141.14,106.19"/>
    </edge>
    <edge id=":v130_110_c2" function="crossing" crossingEdges="v130_110_b130 b130_v130_110">
        <lane id=":v130_110_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,97.50 133.50,97.50" outlineShape="126.40,95.50 133.60,95.50 133.81,98.86 134.02,99.50 126.50,99.50"/>
    </edge>
    <edge id=":v130_110_w0" function="walkingarea">
        <lane id=":v130_110_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="126.50,99.50 126.50,95.50 124.50,95.50 124.50,124.50 126.50,124.50 126.50,120.50"/>
    </edge>
    <edge id=":v130_110_w1" function="walkingarea">
        <lane id=":v130_110_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="133.50,124.50 135.50,124.50 144.50,115.50 144.50,113.50 141.14,113.81 138.39,114.72 136.25,116.25 134.72,118.39 133.81,121.14"/>
    </edge>
    <edge id=":v130_110_w2" function="walkingarea">
        <lane id=":v130_110_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="144.50,106.50 144.50,104.50 135.50,95.50 133.50,95.50 133.81,98.86 134.72,101.61 136.25,103.75 138.39,105.28 141.14,106.19"/>
    </edge>
    <edge id=":v130_165_0" function="internal">
        <lane id=":v130_165_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="128.25,179.50 127.45,173.92 125.06,169.94 121.08,167.55 119.50,167.32"/>
    </edge>
    <edge id=":v130_165_1" function="internal">
        <lane id=":v130_165_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="128.25,179.50 128.25,150.50"/>
    </edge>
    <edge id=":v130_165_6" function="internal">
        <lane id=":v130_165_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="119.50,167.32 115.50,166.75"/>
    </edge>
    <edge id=":v130_165_2" function="internal">
        <lane id=":v130_165_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="131.75,150.50 131.75,179.50"/>
    </edge>
    <edge id=":v130_165_3" function="internal">
        <lane id=":v130_165_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="131.75,150.50 130.89,156.51"/>
    </edge>
    <edge id=":v130_165_7" function="internal">
        <lane id=":v130_165_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="130.89,156.51 130.73,157.61 127.69,162.69 122.61,165.73 115.50,166.75"/>
    </edge>
    <edge id=":v130_165_4" function="internal">
        <lane id=":v130_165_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="115.50,163.25 121.08,162.45 125.06,160.06 127.45,156.08 127.68,154.50"/>
    </edge>
    <edge id=":v130_165_5" function="internal">
        <lane id=":v130_165_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="115.50,163.25 122.61,164.27 127.69,167.31 130.73,172.39 131.18,175.50"/>
    </edge>
    <edge id=":v130_165_8" function="internal">
        <lane id=":v130_165_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="127.68,154.50 128.25,150.50"/>
    </edge>
    <edge id=":v130_165_9" function="internal">
        <lane id=":v130_165_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="131.18,175.50 131.75,179.50"/>
    </edge>
    <edge id=":v130_165_c0" function="crossing" crossingEdges="v130_165_v130_240 v130_240_v130_165">
        <lane id=":v130_165_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,177.50 126.50,177.50" outlineShape="133.60,179.50 126.40,179.50 126.19,176.14 125.98,175.50 133.50,175.50"/>
    </edge>
    <edge id=":v130_165_c1" function="crossing" crossingEdges="v130_165_v130_110 v130_110_v130_165">
        <lane id=":v130_165_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,152.50 133.50,152.50" outlineShape="126.40,150.50 133.60,150.50 133.50,154.50 125.98,154.50 126.19,153.86"/>
    </edge>
    <edge id=":v130_165_c2" function="crossing" crossingEdges="v130_165_l165 l165_v130_165">
        <lane id=":v130_165_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="117.50,168.50 117.50,161.50" outlineShape="115.50,168.60 115.50,161.40 118.86,161.19 119.50,160.98 119.50,169.02 118.86,168.81"/>
    </edge>
    <edge id=":v130_165_w0" function="walkingarea">
        <lane id=":v130_165_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="115.50,168.50 115.50,170.50 124.50,179.50 126.50,179.50 126.19,176.14 125.28,173.39 123.75,171.25 121.61,169.72 118.86,168.81"/>
    </edge>
    <edge id=":v130_165_w1" function="walkingarea">
        <lane id=":v130_165_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="133.50,175.50 133.50,179.50 135.50,179.50 135.50,150.50 133.50,150.50 133.50,154.50"/>
    </edge>
    <edge id=":v130_165_w2" function="walkingarea">
        <lane id=":v130_165_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="126.50,150.50 124.50,150.50 115.50,159.50 115.50,161.50 118.86,161.19 121.61,160.28 123.75,158.75 125.28,156.61 126.19,153.86"/>
    </edge>
    <edge id=":v130_240_0" function="internal">
        <lane id=":v130_240_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="128.25,254.50 128.25,225.50"/>
    </edge>
    <edge id=":v130_240_1" function="internal">
        <lane id=":v130_240_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="128.25,254.50 129.11,248.49"/>
    </edge>
    <edge id=":v130_240_6" function="internal">
        <lane id=":v130_240_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="129.11,248.49 129.27,247.39 132.31,242.31 137.39,239.27 144.50,238.25"/>
    </edge>
    <edge id=":v130_240_2" function="internal">
        <lane id=":v130_240_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="144.50,241.75 138.92,242.55 134.94,244.94 132.55,248.92 131.75,254.50"/>
    </edge>
    <edge id=":v130_240_3" function="internal">
        <lane id=":v130_240_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="144.50,241.75 137.39,240.73 132.31,237.69 129.27,232.61 128.25,225.50"/>
    </edge>
    <edge id=":v130_240_4" function="internal">
        <lane id=":v130_240_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="131.75,225.50 132.55,231.08 134.94,235.06 138.92,237.45 140.50,237.68"/>
    </edge>
    <edge id=":v130_240_5" function="internal">
        <lane id=":v130_240_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="131.75,225.50 131.75,254.50"/>
    </edge>
    <edge id=":v130_240_7" function="internal">
        <lane id=":v130_240_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="140.50,237.68 144.50,238.25"/>
    </edge>
    <edge id=":v130_240_c0" function="crossing" crossingEdges="v130_240_t130 t130_v130_240">
        <lane id=":v130_240_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="133.50,252.50 126.50,252.50" outlineShape="133.60,254.50 126.40,254.50 126.50,250.50 134.02,250.50 133.81,251.14"/>
    </edge>
    <edge id=":v130_240_c1" function="crossing" crossingEdges="v130_240_v270_240 v270_240_v130_240">
        <lane id=":v130_240_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,236.50 142.50,243.50" outlineShape="144.50,236.40 144.50,243.60 141.14,243.81 140.50,244.02 140.50,235.98 141.14,236.19"/>
    </edge>
    <edge id=":v130_240_c2" function="crossing" crossingEdges="v130_240_v130_165 v130_165_v130_240">
        <lane id=":v130_240_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="126.50,227.50 133.50,227.50" outlineShape="126.40,225.50 133.60,225.50 133.81,228.86 134.02,229.50 126.50,229.50"/>
    </edge>
    <edge id=":v130_240_w0" function="walkingarea">
        <lane id=":v130_240_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="126.50,229.50 126.50,225.50 124.50,225.50 124.50,254.50 126.50,254.50 126.50,250.50"/>
    </edge>
    <edge id=":v130_240_w1" function="walkingarea">
        <lane id=":v130_240_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="133.50,254.50 135.50,254.50 144.50,245.50 144.50,243.50 141.14,243.81 138.39,244.72 136.25,246.25 134.72,248.39 133.81,251.14"/>
    </edge>
    <edge id=":v130_240_w2" function="walkingarea">
        <lane id=":v130_240_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="144.50,236.50 144.50,234.50 135.50,225.50 133.50,225.50 133.81,228.86 134.72,231.61 136.25,233.75 138.39,235.28 141.14,236.19"/>
    </edge>
    <edge id=":v270_110_0" function="internal">
        <lane id=":v270_110_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="268.25,124.50 267.45,118.92 265.06,114.94 261.08,112.55 259.50,112.32"/>
    </edge>
    <edge id=":v270_110_1" function="internal">
        <lane id=":v270_110_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="268.25,124.50 268.25,95.50"/>
    </edge>
    <edge id=":v270_110_6" function="internal">
        <lane id=":v270_110_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="259.50,112.32 255.50,111.75"/>
    </edge>
    <edge id=":v270_110_2" function="internal">
        <lane id=":v270_110_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="271.75,95.50 271.75,124.50"/>
    </edge>
    <edge id=":v270_110_3" function="internal">
        <lane id=":v270_110_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="271.75,95.50 270.89,101.51"/>
    </edge>
    <edge id=":v270_110_7" function="internal">
        <lane id=":v270_110_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="270.89,101.51 270.73,102.61 267.69,107.69 262.61,110.73 255.50,111.75"/>
    </edge>
    <edge id=":v270_110_4" function="internal">
        <lane id=":v270_110_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="255.50,108.25 261.08,107.45 265.06,105.06 267.45,101.08 268.25,95.50"/>
    </edge>
    <edge id=":v270_110_5" function="internal">
        <lane id=":v270_110_5_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="255.50,108.25 262.61,109.27 267.69,112.31 270.73,117.39 271.75,124.50"/>
    </edge>
    <edge id=":v270_110_c0" function="crossing" crossingEdges="v270_110_v270_220 v270_220_v270_110">
        <lane id=":v270_110_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,122.50 266.50,122.50" outlineShape="273.50,124.50 266.50,124.50 266.19,121.14 265.98,120.50 273.50,120.50"/>
    </edge>
    <edge id=":v270_110_c1" function="crossing" crossingEdges="v270_110_b270 b270_v270_110">
        <lane id=":v270_110_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,97.50 273.50,97.50" outlineShape="266.50,95.50 273.50,95.50 273.50,99.50 265.98,99.50 266.19,98.86"/>
    </edge>
    <edge id=":v270_110_c2" function="crossing" crossingEdges="v270_110_v130_110 v130_110_v270_110">
        <lane id=":v270_110_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="257.50,113.50 257.50,106.50" outlineShape="255.50,113.60 255.50,106.40 258.86,106.19 259.50,105.98 259.50,114.02 258.86,113.81"/>
    </edge>
    <edge id=":v270_110_w0" function="walkingarea">
        <lane id=":v270_110_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="255.50,113.50 255.50,115.50 264.50,124.50 266.50,124.50 266.19,121.14 265.28,118.39 263.75,116.25 261.61,114.72 258.86,113.81"/>
    </edge>
    <edge id=":v270_110_w1" function="walkingarea">
        <lane id=":v270_110_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="273.50,120.50 273.50,124.50 275.50,124.50 275.50,95.50 273.50,95.50 273.50,99.50"/>
    </edge>
    <edge id=":v270_110_w2" function="walkingarea">
        <lane id=":v270_110_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="266.50,95.50 264.50,95.50 255.50,104.50 255.50,106.50 258.86,106.19 261.61,105.28 263.75,103.75 265.28,101.61 266.19,98.86"/>
    </edge>
    <edge id=":v270_220_0" function="internal">
        <lane id=":v270_220_0_0" index="0" disallow="pedestrian" speed="8.33" length="24.40" width="3.50" shape="268.25,229.90 268.25,205.50"/>
    </edge>
    <edge id=":v270_220_1" function="internal">
        <lane id=":v270_220_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.44" width="3.50" shape="268.25,229.90 269.12,225.55"/>
    </edge>
    <edge id=":v270_220_6" function="internal">
        <lane id=":v270_220_6_0" index="0" disallow="pedestrian" speed="8.33" length="18.18" width="3.50" shape="269.12,225.55 269.27,224.80 272.31,221.16 277.39,218.98 284.50,218.25"/>
    </edge>
    <edge id=":v270_220_2" function="internal">
        <lane id=":v270_220_2_0" index="0" disallow="pedestrian" speed="8.33" length="12.77" width="3.50" shape="284.50,221.75 278.92,222.26 274.94,223.79 272.95,225.90"/>
    </edge>
    <edge id=":v270_220_3" function="internal">
        <lane id=":v270_220_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.17" width="3.50" shape="284.50,221.75 277.39,220.73 272.31,217.69 269.27,212.61 268.82,209.50"/>
    </edge>
    <edge id=":v270_220_7" function="internal">
        <lane id=":v270_220_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.25" width="3.50" shape="272.95,225.90 272.55,226.33 271.75,229.90"/>
    </edge>
    <edge id=":v270_220_8" function="internal">
        <lane id=":v270_220_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="268.82,209.50 268.25,205.50"/>
    </edge>
    <edge id=":v270_220_4" function="internal">
        <lane id=":v270_220_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="271.75,205.50 272.55,211.08 274.94,215.06 278.92,217.45 280.50,217.68"/>
    </edge>
    <edge id=":v270_220_5" function="internal">
        <lane id=":v270_220_5_0" index="0" disallow="pedestrian" speed="8.33" length="24.40" width="3.50" shape="271.75,205.50 271.75,229.90"/>
    </edge>
    <edge id=":v270_220_9" function="internal">
        <lane id=":v270_220_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="280.50,217.68 284.50,218.25"/>
    </edge>
    <edge id=":v270_220_c0" function="crossing" crossingEdges="v270_220_v270_240 v270_240_v270_220">
        <lane id=":v270_220_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,227.90 266.50,227.90" outlineShape="273.50,229.90 266.50,229.90 266.50,225.90 275.27,225.90 274.72,226.34 273.81,227.94"/>
    </edge>
    <edge id=":v270_220_c1" function="crossing" crossingEdges="v270_220_r220 r220_v270_220">
        <lane id=":v270_220_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="282.50,216.50 282.50,223.50" outlineShape="284.50,216.40 284.50,223.60 281.14,223.68 280.50,223.80 280.50,215.98 281.14,216.19"/>
    </edge>
    <edge id=":v270_220_c2" function="crossing" crossingEdges="v270_220_v270_110 v270_110_v270_220">
        <lane id=":v270_220_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,207.50 273.50,207.50" outlineShape="266.50,205.50 273.50,205.50 273.81,208.86 274.02,209.50 266.50,209.50"/>
    </edge>
    <edge id=":v270_220_w0" function="walkingarea">
        <lane id=":v270_220_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="266.50,209.50 266.50,205.50 264.50,205.50 264.50,229.90 266.50,229.90 266.50,225.90"/>
    </edge>
    <edge id=":v270_220_w1" function="walkingarea">
        <lane id=":v270_220_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.94" width="4.00" shape="273.50,229.90 275.50,229.90 284.50,225.50 284.50,223.50 281.14,223.68 278.39,224.21 276.25,225.10 274.72,226.34 273.81,227.94"/>
    </edge>
    <edge id=":v270_220_w2" function="walkingarea">
        <lane id=":v270_220_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="284.50,216.50 284.50,214.50 275.50,205.50 273.50,205.50 273.81,208.86 274.72,211.61 276.25,213.75 278.39,215.28 281.14,216.19"/>
    </edge>
    <edge id=":v270_240_0" function="internal">
        <lane id=":v270_240_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="268.25,254.50 267.45,248.92 265.06,244.94 261.08,242.55 259.50,242.32"/>
    </edge>
    <edge id=":v270_240_1" function="internal">
        <lane id=":v270_240_1_0" index="0" disallow="pedestrian" speed="8.33" length="24.40" width="3.50" shape="268.25,254.50 268.25,230.10"/>
    </edge>
    <edge id=":v270_240_6" function="internal">
        <lane id=":v270_240_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="259.50,242.32 255.50,241.75"/>
    </edge>
    <edge id=":v270_240_2" function="internal">
        <lane id=":v270_240_2_0" index="0" disallow="pedestrian" speed="8.33" length="24.40" width="3.50" shape="271.75,230.10 271.75,254.50"/>
    </edge>
    <edge id=":v270_240_3" function="internal">
        <lane id=":v270_240_3_0" index="0" disallow="pedestrian" speed="8.33" length="4.44" width="3.50" shape="271.75,230.10 270.88,234.45"/>
    </edge>
    <edge id=":v270_240_7" function="internal">
        <lane id=":v270_240_7_0" index="0" disallow="pedestrian" speed="8.33" length="18.18" width="3.50" shape="270.88,234.45 270.73,235.20 267.69,238.84 262.61,241.02 255.50,241.75"/>
    </edge>
    <edge id=":v270_240_4" function="internal">
        <lane id=":v270_240_4_0" index="0" disallow="pedestrian" speed="8.33" length="17.02" width="3.50" shape="255.50,238.25 261.08,237.74 265.06,236.21 267.45,233.67 268.25,230.10"/>
    </edge>
    <edge id=":v270_240_5" function="internal">
        <lane id=":v270_240_5_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="255.50,238.25 262.61,239.27 267.69,242.31 270.73,247.39 271.75,254.50"/>
    </edge>
    <edge id=":v270_240_c0" function="crossing" crossingEdges="v270_240_t270 t270_v270_240">
        <lane id=":v270_240_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="273.50,252.50 266.50,252.50" outlineShape="273.50,254.50 266.50,254.50 266.19,251.14 265.98,250.50 273.50,250.50"/>
    </edge>
    <edge id=":v270_240_c1" function="crossing" crossingEdges="v270_240_v270_220 v270_220_v270_240">
        <lane id=":v270_240_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="266.50,232.10 273.50,232.10" outlineShape="266.50,230.10 273.50,230.10 273.50,234.10 264.73,234.10 265.28,233.66 266.19,232.06"/>
    </edge>
    <edge id=":v270_240_c2" function="crossing" crossingEdges="v270_240_v130_240 v130_240_v270_240">
        <lane id=":v270_240_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="257.50,243.50 257.50,236.50" outlineShape="255.50,243.60 255.50,236.40 258.86,236.32 259.50,236.20 259.50,244.02 258.86,243.81"/>
    </edge>
    <edge id=":v270_240_w0" function="walkingarea">
        <lane id=":v270_240_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="255.50,243.50 255.50,245.50 264.50,254.50 266.50,254.50 266.19,251.14 265.28,248.39 263.75,246.25 261.61,244.72 258.86,243.81"/>
    </edge>
    <edge id=":v270_240_w1" function="walkingarea">
        <lane id=":v270_240_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="273.50,250.50 273.50,254.50 275.50,254.50 275.50,230.10 273.50,230.10 273.50,234.10"/>
    </edge>
    <edge id=":v270_240_w2" function="walkingarea">
        <lane id=":v270_240_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.94" width="4.00" shape="266.50,230.10 264.50,230.10 255.50,234.50 255.50,236.50 258.86,236.32 261.61,235.79 263.75,234.90 265.28,233.66 266.19,232.06"/>
    </edge>

    <edge id="b130_b270" from="b130" to="b270" priority="2">
        <lane id="b130_b270_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="144.50,-4.50 255.50,-4.50"/>
        <lane id="b130_b270_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="144.50,-1.75 255.50,-1.75"/>
    </edge>
    <edge id="b130_c00" from="b130" to="c00.b130" priority="2">
        <lane id="b130_c00_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="115.50,4.50 14.27,4.50"/>
        <lane id="b130_c00_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="115.50,1.75 14.27,1.75"/>
    </edge>
    <edge id="b130_v130_110" from="b130" to="v130_110" priority="2">
        <lane id="b130_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.00" shape="134.50,14.50 134.50,95.50"/>
        <lane id="b130_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="131.75,14.50 131.75,95.50"/>
    </edge>
    <edge id="b270_b130" from="b270" to="b130" priority="2">
        <lane id="b270_b130_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="255.50,4.50 144.50,4.50"/>
        <lane id="b270_b130_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="255.50,1.75 144.50,1.75"/>
    </edge>
    <edge id="b270_c10" from="b270" to="c10.b270" priority="2">
        <lane id="b270_c10_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="284.50,-4.50 385.73,-4.50"/>
        <lane id="b270_c10_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="284.50,-1.75 385.73,-1.75"/>
    </edge>
    <edge id="b270_v270_110" from="b270" to="v270_110" priority="2">
        <lane id="b270_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.00" shape="274.50,14.50 274.50,95.50"/>
        <lane id="b270_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="271.75,14.50 271.75,95.50"/>
    </edge>
    <edge id="c00.b130.l165" from="c00.b130" to="c00.l165" priority="2" shape="14.00,0.00 11.27,0.27 8.64,1.07 6.22,2.36 4.10,4.10 2.36,6.22 1.07,8.64 0.27,11.27 0.00,14.00">
        <lane id="c00.b130.l165_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="14.17,4.50 12.15,4.70 10.37,5.25 8.73,6.12 7.30,7.30 6.12,8.73 5.25,10.37 4.70,12.15 4.50,14.17"/>
        <lane id="c00.b130.l165_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="13.90,1.77 11.61,1.99 9.31,2.69 7.20,3.82 5.34,5.34 3.82,7.20 2.69,9.31 1.99,11.61 1.77,13.90"/>
    </edge>
    <edge id="c00.l165.b130" from="c00.l165" to="c00.b130" priority="2" shape="0.00,14.00 0.27,11.27 1.07,8.64 2.36,6.22 4.10,4.10 6.22,2.36 8.64,1.07 11.27,0.27 14.00,0.00">
        <lane id="c00.l165.b130_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="-4.45,13.29 -4.16,10.39 -3.11,6.91 -1.40,3.71 0.90,0.90 3.71,-1.40 6.91,-3.11 10.39,-4.16 13.29,-4.45"/>
        <lane id="c00.l165.b130_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="-1.71,13.56 -1.45,10.93 -0.55,7.97 0.90,5.24 2.86,2.86 5.24,0.90 7.97,-0.55 10.93,-1.45 13.56,-1.71"/>
    </edge>
    <edge id="c00_b130" from="c00.b130" to="b130" priority="2">
        <lane id="c00_b130_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="14.27,-4.50 115.50,-4.50"/>
        <lane id="c00_b130_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="14.27,-1.75 115.50,-1.75"/>
    </edge>
    <edge id="c00_l165" from="c00.l165" to="l165" priority="2">
        <lane id="c00_l165_0" index="0" allow="pedestrian" speed="8.33" length="136.23" width="2.00" shape="4.50,14.27 4.50,150.50"/>
        <lane id="c00_l165_1" index="1" disallow="pedestrian" speed="8.33" length="136.23" width="3.50" shape="1.75,14.27 1.75,150.50"/>
    </edge>
    <edge id="c01.l165.t130" from="c01.l165" to="c01.t130" priority="2" shape="0.00,316.00 0.27,318.73 1.07,321.36 2.36,323.78 4.10,325.90 6.22,327.64 8.64,328.93 11.27,329.73 14.00,330.00">
        <lane id="c01.l165.t130_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="4.50,315.83 4.70,317.85 5.25,319.63 6.12,321.27 7.30,322.70 8.73,323.88 10.37,324.75 12.15,325.30 14.17,325.50"/>
        <lane id="c01.l165.t130_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="1.77,316.10 1.99,318.39 2.69,320.69 3.82,322.80 5.34,324.66 7.20,326.18 9.31,327.31 11.61,328.01 13.90,328.23"/>
    </edge>
    <edge id="c01.t130.l165" from="c01.t130" to="c01.l165" priority="2" shape="14.00,330.00 11.27,329.73 8.64,328.93 6.22,327.64 4.10,325.90 2.36,323.78 1.07,321.36 0.27,318.73 0.00,316.00">
        <lane id="c01.t130.l165_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="13.29,334.45 10.39,334.16 6.91,333.11 3.71,331.40 0.90,329.10 -1.40,326.29 -3.11,323.09 -4.16,319.61 -4.45,316.71"/>
        <lane id="c01.t130.l165_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="13.56,331.71 10.93,331.45 7.97,330.55 5.24,329.10 2.86,327.14 0.90,324.76 -0.55,322.03 -1.45,319.07 -1.71,316.44"/>
    </edge>
    <edge id="c01_l165" from="c01.l165" to="l165" priority="2">
        <lane id="c01_l165_0" index="0" allow="pedestrian" speed="8.33" length="136.23" width="2.00" shape="-4.50,315.73 -4.50,179.50"/>
        <lane id="c01_l165_1" index="1" disallow="pedestrian" speed="8.33" length="136.23" width="3.50" shape="-1.75,315.73 -1.75,179.50"/>
    </edge>
    <edge id="c01_t130" from="c01.t130" to="t130" priority="2">
        <lane id="c01_t130_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="14.27,325.50 115.50,325.50"/>
        <lane id="c01_t130_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="14.27,328.25 115.50,328.25"/>
    </edge>
    <edge id="c10.b270.r220" from="c10.b270" to="c10.r220" priority="2" shape="386.00,0.00 388.73,0.27 391.36,1.07 393.78,2.36 395.90,4.10 397.64,6.22 398.93,8.64 399.73,11.27 400.00,14.00">
        <lane id="c10.b270.r220_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="386.71,-4.45 389.61,-4.16 393.09,-3.11 396.29,-1.40 399.10,0.90 401.40,3.71 403.11,6.91 404.16,10.39 404.45,13.29"/>
        <lane id="c10.b270.r220_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="386.44,-1.71 389.07,-1.45 392.03,-0.55 394.76,0.90 397.14,2.86 399.10,5.24 400.55,7.97 401.45,10.93 401.71,13.56"/>
    </edge>
    <edge id="c10.r220.b270" from="c10.r220" to="c10.b270" priority="2" shape="400.00,14.00 399.73,11.27 398.93,8.64 397.64,6.22 395.90,4.10 393.78,2.36 391.36,1.07 388.73,0.27 386.00,0.00">
        <lane id="c10.r220.b270_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="395.50,14.17 395.30,12.15 394.75,10.37 393.88,8.73 392.70,7.30 391.27,6.12 389.63,5.25 387.85,4.70 385.83,4.50"/>
        <lane id="c10.r220.b270_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="398.23,13.90 398.01,11.61 397.31,9.31 396.18,7.20 394.66,5.34 392.80,3.82 390.69,2.69 388.39,1.99 386.10,1.77"/>
    </edge>
    <edge id="c10_b270" from="c10.b270" to="b270" priority="2">
        <lane id="c10_b270_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="385.73,4.50 284.50,4.50"/>
        <lane id="c10_b270_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="385.73,1.75 284.50,1.75"/>
    </edge>
    <edge id="c10_r220" from="c10.r220" to="r220" priority="2">
        <lane id="c10_r220_0" index="0" allow="pedestrian" speed="8.33" length="191.23" width="2.00" shape="404.50,14.27 404.50,205.50"/>
        <lane id="c10_r220_1" index="1" disallow="pedestrian" speed="8.33" length="191.23" width="3.50" shape="401.75,14.27 401.75,205.50"/>
    </edge>
    <edge id="c11.r220.t270" from="c11.r220" to="c11.t270" priority="2" shape="400.00,316.00 399.73,318.73 398.93,321.36 397.64,323.78 395.90,325.90 393.78,327.64 391.36,328.93 388.73,329.73 386.00,330.00">
        <lane id="c11.r220.t270_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="404.45,316.71 404.16,319.61 403.11,323.09 401.40,326.29 399.10,329.10 396.29,331.40 393.09,333.11 389.61,334.16 386.71,334.45"/>
        <lane id="c11.r220.t270_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="401.71,316.44 401.45,319.07 400.55,322.03 399.10,324.76 397.14,327.14 394.76,329.10 392.03,330.55 389.07,331.45 386.44,331.71"/>
    </edge>
    <edge id="c11.t270.r220" from="c11.t270" to="c11.r220" priority="2" shape="386.00,330.00 388.73,329.73 391.36,328.93 393.78,327.64 395.90,325.90 397.64,323.78 398.93,321.36 399.73,318.73 400.00,316.00">
        <lane id="c11.t270.r220_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="385.83,325.50 387.85,325.30 389.63,324.75 391.27,323.88 392.70,322.70 393.88,321.27 394.75,319.63 395.30,317.85 395.50,315.83"/>
        <lane id="c11.t270.r220_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="386.10,328.23 388.39,328.01 390.69,327.31 392.80,326.18 394.66,324.66 396.18,322.80 397.31,320.69 398.01,318.39 398.23,316.10"/>
    </edge>
    <edge id="c11_r220" from="c11.r220" to="r220" priority="2">
        <lane id="c11_r220_0" index="0" allow="pedestrian" speed="8.33" length="81.23" width="2.00" shape="395.50,315.73 395.50,234.50"/>
        <lane id="c11_r220_1" index="1" disallow="pedestrian" speed="8.33" length="81.23" width="3.50" shape="398.25,315.73 398.25,234.50"/>
    </edge>
    <edge id="c11_t270" from="c11.t270" to="t270" priority="2">
        <lane id="c11_t270_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="385.73,334.50 284.50,334.50"/>
        <lane id="c11_t270_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="385.73,331.75 284.50,331.75"/>
    </edge>
    <edge id="l165_c00" from="l165" to="c00.l165" priority="2">
        <lane id="l165_c00_0" index="0" allow="pedestrian" speed="8.33" length="136.23" width="2.00" shape="-4.50,150.50 -4.50,14.27"/>
        <lane id="l165_c00_1" index="1" disallow="pedestrian" speed="8.33" length="136.23" width="3.50" shape="-1.75,150.50 -1.75,14.27"/>
    </edge>
    <edge id="l165_c01" from="l165" to="c01.l165" priority="2">
        <lane id="l165_c01_0" index="0" allow="pedestrian" speed="8.33" length="136.23" width="2.00" shape="4.50,179.50 4.50,315.73"/>
        <lane id="l165_c01_1" index="1" disallow="pedestrian" speed="8.33" length="136.23" width="3.50" shape="1.75,179.50 1.75,315.73"/>
    </edge>
    <edge id="l165_v130_165" from="l165" to="v130_165" priority="1">
        <lane id="l165_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="14.50,160.50 115.50,160.50"/>
        <lane id="l165_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="14.50,163.25 115.50,163.25"/>
    </edge>
    <edge id="r220_c10" from="r220" to="c10.r220" priority="2">
        <lane id="r220_c10_0" index="0" allow="pedestrian" speed="8.33" length="191.23" width="2.00" shape="395.50,205.50 395.50,14.27"/>
        <lane id="r220_c10_1" index="1" disallow="pedestrian" speed="8.33" length="191.23" width="3.50" shape="398.25,205.50 398.25,14.27"/>
    </edge>
    <edge id="r220_c11" from="r220" to="c11.r220" priority="2">
        <lane id="r220_c11_0" index="0" allow="pedestrian" speed="8.33" length="81.23" width="2.00" shape="404.50,234.50 404.50,315.73"/>
        <lane id="r220_c11_1" index="1" disallow="pedestrian" speed="8.33" length="81.23" width="3.50" shape="401.75,234.50 401.75,315.73"/>
    </edge>
    <edge id="r220_v270_220" from="r220" to="v270_220" priority="1">
        <lane id="r220_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="385.50,224.50 284.50,224.50"/>
        <lane id="r220_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="385.50,221.75 284.50,221.75"/>
    </edge>
    <edge id="t130_c01" from="t130" to="c01.t130" priority="2">
        <lane id="t130_c01_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="115.50,334.50 14.27,334.50"/>
        <lane id="t130_c01_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="115.50,331.75 14.27,331.75"/>
    </edge>
    <edge id="t130_t270" from="t130" to="t270" priority="2">
        <lane id="t130_t270_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="144.50,325.50 255.50,325.50"/>
        <lane id="t130_t270_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="144.50,328.25 255.50,328.25"/>
    </edge>
    <edge id="t130_v130_240" from="t130" to="v130_240" priority="2">
        <lane id="t130_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="61.00" width="2.00" shape="125.50,315.50 125.50,254.50"/>
        <lane id="t130_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="61.00" width="3.50" shape="128.25,315.50 128.25,254.50"/>
    </edge>
    <edge id="t270_c11" from="t270" to="c11.t270" priority="2">
        <lane id="t270_c11_0" index="0" allow="pedestrian" speed="8.33" length="101.23" width="2.00" shape="284.50,325.50 385.73,325.50"/>
        <lane id="t270_c11_1" index="1" disallow="pedestrian" speed="8.33" length="101.23" width="3.50" shape="284.50,328.25 385.73,328.25"/>
    </edge>
    <edge id="t270_t130" from="t270" to="t130" priority="2">
        <lane id="t270_t130_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="255.50,334.50 144.50,334.50"/>
        <lane id="t270_t130_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="255.50,331.75 144.50,331.75"/>
    </edge>
    <edge id="t270_v270_240" from="t270" to="v270_240" priority="2">
        <lane id="t270_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="61.00" width="2.00" shape="265.50,315.50 265.50,254.50"/>
        <lane id="t270_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="61.00" width="3.50" shape="268.25,315.50 268.25,254.50"/>
    </edge>
    <edge id="v130_110_b130" from="v130_110" to="b130" priority="2">
        <lane id="v130_110_b130_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.00" shape="125.50,95.50 125.50,14.50"/>
        <lane id="v130_110_b130_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="128.25,95.50 128.25,14.50"/>
    </edge>
    <edge id="v130_110_v130_165" from="v130_110" to="v130_165" priority="2">
        <lane id="v130_110_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="26.00" width="2.00" shape="134.50,124.50 134.50,150.50"/>
        <lane id="v130_110_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="26.00" width="3.50" shape="131.75,124.50 131.75,150.50"/>
    </edge>
    <edge id="v130_110_v270_110" from="v130_110" to="v270_110" priority="1">
        <lane id="v130_110_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="144.50,105.50 255.50,105.50"/>
        <lane id="v130_110_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="144.50,108.25 255.50,108.25"/>
    </edge>
    <edge id="v130_165_l165" from="v130_165" to="l165" priority="1">
        <lane id="v130_165_l165_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="115.50,169.50 14.50,169.50"/>
        <lane id="v130_165_l165_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="115.50,166.75 14.50,166.75"/>
    </edge>
    <edge id="v130_165_v130_110" from="v130_165" to="v130_110" priority="2">
        <lane id="v130_165_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="26.00" width="2.00" shape="125.50,150.50 125.50,124.50"/>
        <lane id="v130_165_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="26.00" width="3.50" shape="128.25,150.50 128.25,124.50"/>
    </edge>
    <edge id="v130_165_v130_240" from="v130_165" to="v130_240" priority="2">
        <lane id="v130_165_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.00" shape="134.50,179.50 134.50,225.50"/>
        <lane id="v130_165_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="131.75,179.50 131.75,225.50"/>
    </edge>
    <edge id="v130_240_t130" from="v130_240" to="t130" priority="2">
        <lane id="v130_240_t130_0" index="0" allow="pedestrian" speed="8.33" length="61.00" width="2.00" shape="134.50,254.50 134.50,315.50"/>
        <lane id="v130_240_t130_1" index="1" disallow="pedestrian" speed="8.33" length="61.00" width="3.50" shape="131.75,254.50 131.75,315.50"/>
    </edge>
    <edge id="v130_240_v130_165" from="v130_240" to="v130_165" priority="2">
        <lane id="v130_240_v130_165_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.00" shape="125.50,225.50 125.50,179.50"/>
        <lane id="v130_240_v130_165_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="128.25,225.50 128.25,179.50"/>
    </edge>
    <edge id="v130_240_v270_240" from="v130_240" to="v270_240" priority="1">
        <lane id="v130_240_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="144.50,235.50 255.50,235.50"/>
        <lane id="v130_240_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="144.50,238.25 255.50,238.25"/>
    </edge>
    <edge id="v270_110_b270" from="v270_110" to="b270" priority="2">
        <lane id="v270_110_b270_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.00" shape="265.50,95.50 265.50,14.50"/>
        <lane id="v270_110_b270_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="268.25,95.50 268.25,14.50"/>
    </edge>
    <edge id="v270_110_v130_110" from="v270_110" to="v130_110" priority="1">
        <lane id="v270_110_v130_110_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="255.50,114.50 144.50,114.50"/>
        <lane id="v270_110_v130_110_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="255.50,111.75 144.50,111.75"/>
    </edge>
    <edge id="v270_110_v270_220" from="v270_110" to="v270_220" priority="2">
        <lane id="v270_110_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.00" shape="274.50,124.50 274.50,205.50"/>
        <lane id="v270_110_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="271.75,124.50 271.75,205.50"/>
    </edge>
    <edge id="v270_220_r220" from="v270_220" to="r220" priority="1">
        <lane id="v270_220_r220_0" index="0" allow="pedestrian" speed="8.33" length="101.00" width="2.00" shape="284.50,215.50 385.50,215.50"/>
        <lane id="v270_220_r220_1" index="1" disallow="pedestrian" speed="8.33" length="101.00" width="3.50" shape="284.50,218.25 385.50,218.25"/>
    </edge>
    <edge id="v270_220_v270_110" from="v270_220" to="v270_110" priority="2">
        <lane id="v270_220_v270_110_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.00" shape="265.50,205.50 265.50,124.50"/>
        <lane id="v270_220_v270_110_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="268.25,205.50 268.25,124.50"/>
    </edge>
    <edge id="v270_220_v270_240" from="v270_220" to="v270_240" priority="2">
        <lane id="v270_220_v270_240_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="274.50,229.90 274.50,230.10"/>
        <lane id="v270_220_v270_240_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" width="3.50" shape="271.75,229.90 271.75,230.10"/>
    </edge>
    <edge id="v270_240_t270" from="v270_240" to="t270" priority="2">
        <lane id="v270_240_t270_0" index="0" allow="pedestrian" speed="8.33" length="61.00" width="2.00" shape="274.50,254.50 274.50,315.50"/>
        <lane id="v270_240_t270_1" index="1" disallow="pedestrian" speed="8.33" length="61.00" width="3.50" shape="271.75,254.50 271.75,315.50"/>
    </edge>
    <edge id="v270_240_v130_240" from="v270_240" to="v130_240" priority="1">
        <lane id="v270_240_v130_240_0" index="0" allow="pedestrian" speed="8.33" length="111.00" width="2.00" shape="255.50,244.50 144.50,244.50"/>
        <lane id="v270_240_v130_240_1" index="1" disallow="pedestrian" speed="8.33" length="111.00" width="3.50" shape="255.50,241.75 144.50,241.75"/>
    </edge>
    <edge id="v270_240_v270_220" from="v270_240" to="v270_220" priority="2">
        <lane id="v270_240_v270_220_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="265.50,230.10 265.50,229.90"/>
        <lane id="v270_240_v270_220_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" width="3.50" shape="268.25,230.10 268.25,229.90"/>
    </edge>

    <tlLogic id="b130" type="static" programID="0" offset="0">
        <phase duration="36" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="b270" type="static" programID="0" offset="0">
        <phase duration="36" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="l165" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="r220" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="t130" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="t270" type="static" programID="0" offset="0">
        <phase duration="36" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="v130_165" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="v270_220" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="36" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>

    <junction id="b130" type="traffic_light" x="130.00" y="0.00" incLanes="v130_110_b130_0 v130_110_b130_1 b270_b130_0 b270_b130_1 c00_b130_0 c00_b130_1 :b130_w1_0 :b130_w2_0 :b130_w0_0" intLanes=":b130_6_0 :b130_7_0 :b130_8_0 :b130_3_0 :b130_4_0 :b130_9_0 :b130_c0_0 :b130_c1_0 :b130_c2_0" shape="124.50,14.50 135.50,14.50 135.75,11.75 136.50,9.50 137.75,7.75 139.50,6.50 141.75,5.75 144.50,5.50 144.50,-5.50 115.50,-5.50 115.50,5.50 118.25,5.75 120.50,6.50 122.25,7.75 123.50,9.50 124.25,11.75" radius="9.00">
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
    <junction id="b270" type="traffic_light" x="270.00" y="0.00" incLanes="v270_110_b270_0 v270_110_b270_1 c10_b270_0 c10_b270_1 b130_b270_0 b130_b270_1 :b270_w1_0 :b270_w2_0 :b270_w0_0" intLanes=":b270_6_0 :b270_7_0 :b270_8_0 :b270_3_0 :b270_4_0 :b270_9_0 :b270_c0_0 :b270_c1_0 :b270_c2_0" shape="264.50,14.50 275.50,14.50 275.75,11.75 276.50,9.50 277.75,7.75 279.50,6.50 281.75,5.75 284.50,5.50 284.50,-5.50 255.50,-5.50 255.50,5.50 258.25,5.75 260.50,6.50 262.25,7.75 263.50,9.50 264.25,11.75" radius="9.00">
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
    <junction id="c00.b130" type="priority" x="14.00" y="0.00" incLanes="b130_c00_0 b130_c00_1 c00.l165.b130_0 c00.l165.b130_1 :c00.b130_w1_0" intLanes=":c00.b130_0_0 :c00.b130_1_0 :c00.b130_c0_0" shape="14.27,5.50 14.27,-5.50 13.87,-5.50 13.73,-5.49 13.59,-5.48 13.19,-5.45" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c00.l165" type="priority" x="0.00" y="14.00" incLanes="l165_c00_0 l165_c00_1 c00.b130.l165_0 c00.b130.l165_1 :c00.l165_w1_0" intLanes=":c00.l165_0_0 :c00.l165_1_0 :c00.l165_c0_0" shape="-5.50,14.27 5.50,14.27 -5.45,13.19 -5.48,13.59 -5.49,13.73 -5.50,13.87" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c01.l165" type="priority" x="0.00" y="316.00" incLanes="c01.t130.l165_0 c01.t130.l165_1 l165_c01_0 l165_c01_1 :c01.l165_w1_0" intLanes=":c01.l165_0_0 :c01.l165_1_0 :c01.l165_c0_0" shape="-5.45,316.81 5.50,315.73 -5.50,315.73 -5.50,316.13 -5.49,316.27 -5.48,316.41" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c01.t130" type="priority" x="14.00" y="330.00" incLanes="t130_c01_0 t130_c01_1 c01.l165.t130_0 c01.l165.t130_1 :c01.t130_w1_0" intLanes=":c01.t130_0_0 :c01.t130_1_0 :c01.t130_c0_0" shape="14.27,335.50 14.27,324.50 13.19,335.45 13.59,335.48 13.73,335.49 13.87,335.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c10.b270" type="priority" x="386.00" y="0.00" incLanes="c10.r220.b270_0 c10.r220.b270_1 b270_c10_0 b270_c10_1 :c10.b270_w1_0" intLanes=":c10.b270_0_0 :c10.b270_1_0 :c10.b270_c0_0" shape="385.73,5.50 386.81,-5.45 386.41,-5.48 386.27,-5.49 386.13,-5.50 385.73,-5.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c10.r220" type="priority" x="400.00" y="14.00" incLanes="r220_c10_0 r220_c10_1 c10.b270.r220_0 c10.b270.r220_1 :c10.r220_w1_0" intLanes=":c10.r220_0_0 :c10.r220_1_0 :c10.r220_c0_0" shape="394.50,14.27 405.50,14.27 405.50,13.87 405.49,13.73 405.48,13.59 405.45,13.19" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c11.r220" type="priority" x="400.00" y="316.00" incLanes="r220_c11_0 r220_c11_1 c11.t270.r220_0 c11.t270.r220_1 :c11.r220_w1_0" intLanes=":c11.r220_0_0 :c11.r220_1_0 :c11.r220_c0_0" shape="405.50,315.73 394.50,315.73 405.45,316.81 405.48,316.41 405.49,316.27 405.50,316.13" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="c11.t270" type="priority" x="386.00" y="330.00" incLanes="c11.r220.t270_0 c11.r220.t270_1 t270_c11_0 t270_c11_1 :c11.t270_w1_0" intLanes=":c11.t270_0_0 :c11.t270_1_0 :c11.t270_c0_0" shape="386.81,335.45 385.73,324.50 385.73,335.50 386.13,335.50 386.27,335.49 386.41,335.48" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="l165" type="traffic_light" x="0.00" y="165.00" incLanes="c01_l165_0 c01_l165_1 v130_165_l165_0 v130_165_l165_1 c00_l165_0 c00_l165_1 :l165_w1_0 :l165_w2_0 :l165_w0_0" intLanes=":l165_0_0 :l165_6_0 :l165_7_0 :l165_8_0 :l165_9_0 :l165_5_0 :l165_c0_0 :l165_c1_0 :l165_c2_0" shape="-5.50,179.50 5.50,179.50 5.75,176.75 6.50,174.50 7.75,172.75 9.50,171.50 11.75,170.75 14.50,170.50 14.50,159.50 11.75,159.25 9.50,158.50 7.75,157.25 6.50,155.50 5.75,153.25 5.50,150.50 -5.50,150.50" radius="9.00">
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
    <junction id="r220" type="traffic_light" x="400.00" y="220.00" incLanes="c11_r220_0 c11_r220_1 c10_r220_0 c10_r220_1 v270_220_r220_0 v270_220_r220_1 :r220_w1_0 :r220_w2_0 :r220_w0_0" intLanes=":r220_6_0 :r220_1_0 :r220_2_0 :r220_7_0 :r220_8_0 :r220_9_0 :r220_c0_0 :r220_c1_0 :r220_c2_0" shape="394.50,234.50 405.50,234.50 405.50,205.50 394.50,205.50 394.25,208.25 393.50,210.50 392.25,212.25 390.50,213.50 388.25,214.25 385.50,214.50 385.50,225.50 388.25,225.75 390.50,226.50 392.25,227.75 393.50,229.50 394.25,231.75" radius="9.00">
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
    <junction id="t130" type="traffic_light" x="130.00" y="330.00" incLanes="t270_t130_0 t270_t130_1 v130_240_t130_0 v130_240_t130_1 c01_t130_0 c01_t130_1 :t130_w1_0 :t130_w2_0 :t130_w0_0" intLanes=":t130_0_0 :t130_6_0 :t130_7_0 :t130_8_0 :t130_9_0 :t130_5_0 :t130_c0_0 :t130_c1_0 :t130_c2_0" shape="144.50,335.50 144.50,324.50 141.75,324.25 139.50,323.50 137.75,322.25 136.50,320.50 135.75,318.25 135.50,315.50 124.50,315.50 124.25,318.25 123.50,320.50 122.25,322.25 120.50,323.50 118.25,324.25 115.50,324.50 115.50,335.50" radius="9.00">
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
    <junction id="t270" type="traffic_light" x="270.00" y="330.00" incLanes="c11_t270_0 c11_t270_1 v270_240_t270_0 v270_240_t270_1 t130_t270_0 t130_t270_1 :t270_w1_0 :t270_w2_0 :t270_w0_0" intLanes=":t270_0_0 :t270_6_0 :t270_7_0 :t270_8_0 :t270_9_0 :t270_5_0 :t270_c0_0 :t270_c1_0 :t270_c2_0" shape="284.50,335.50 284.50,324.50 281.75,324.25 279.50,323.50 277.75,322.25 276.50,320.50 275.75,318.25 275.50,315.50 264.50,315.50 264.25,318.25 263.50,320.50 262.25,322.25 260.50,323.50 258.25,324.25 255.50,324.50 255.50,335.50" radius="9.00">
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
    <junction id="v130_110" type="priority" x="130.00" y="110.00" incLanes="v130_165_v130_110_0 v130_165_v130_110_1 v270_110_v130_110_0 v270_110_v130_110_1 b130_v130_110_0 b130_v130_110_1 :v130_110_w1_0 :v130_110_w2_0 :v130_110_w0_0" intLanes=":v130_110_0_0 :v130_110_6_0 :v130_110_2_0 :v130_110_3_0 :v130_110_7_0 :v130_110_5_0 :v130_110_c0_0 :v130_110_c1_0 :v130_110_c2_0" shape="124.50,124.50 135.50,124.50 135.75,121.75 136.50,119.50 137.75,117.75 139.50,116.50 141.75,115.75 144.50,115.50 144.50,104.50 141.75,104.25 139.50,103.50 137.75,102.25 136.50,100.50 135.75,98.25 135.50,95.50 124.50,95.50" radius="9.00">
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
    <junction id="v130_165" type="traffic_light" x="130.00" y="165.00" incLanes="v130_240_v130_165_0 v130_240_v130_165_1 v130_110_v130_165_0 v130_110_v130_165_1 l165_v130_165_0 l165_v130_165_1 :v130_165_w1_0 :v130_165_w2_0 :v130_165_w0_0" intLanes=":v130_165_6_0 :v130_165_1_0 :v130_165_2_0 :v130_165_7_0 :v130_165_8_0 :v130_165_9_0 :v130_165_c0_0 :v130_165_c1_0 :v130_165_c2_0" shape="124.50,179.50 135.50,179.50 135.50,150.50 124.50,150.50 124.25,153.25 123.50,155.50 122.25,157.25 120.50,158.50 118.25,159.25 115.50,159.50 115.50,170.50 118.25,170.75 120.50,171.50 122.25,172.75 123.50,174.50 124.25,176.75" radius="9.00">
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
    <junction id="v130_240" type="priority" x="130.00" y="240.00" incLanes="t130_v130_240_0 t130_v130_240_1 v270_240_v130_240_0 v270_240_v130_240_1 v130_165_v130_240_0 v130_165_v130_240_1 :v130_240_w1_0 :v130_240_w2_0 :v130_240_w0_0" intLanes=":v130_240_0_0 :v130_240_6_0 :v130_240_2_0 :v130_240_3_0 :v130_240_7_0 :v130_240_5_0 :v130_240_c0_0 :v130_240_c1_0 :v130_240_c2_0" shape="124.50,254.50 135.50,254.50 135.75,251.75 136.50,249.50 137.75,247.75 139.50,246.50 141.75,245.75 144.50,245.50 144.50,234.50 141.75,234.25 139.50,233.50 137.75,232.25 136.50,230.50 135.75,228.25 135.50,225.50 124.50,225.50" radius="9.00">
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
    <junction id="v270_110" type="priority" x="270.00" y="110.00" incLanes="v270_220_v270_110_0 v270_220_v270_110_1 b270_v270_110_0 b270_v270_110_1 v130_110_v270_110_0 v130_110_v270_110_1 :v270_110_w1_0 :v270_110_w2_0 :v270_110_w0_0" intLanes=":v270_110_6_0 :v270_110_1_0 :v270_110_2_0 :v270_110_7_0 :v270_110_4_0 :v270_110_5_0 :v270_110_c0_0 :v270_110_c1_0 :v270_110_c2_0" shape="264.50,124.50 275.50,124.50 275.50,95.50 264.50,95.50 264.25,98.25 263.50,100.50 262.25,102.25 260.50,103.50 258.25,104.25 255.50,104.50 255.50,115.50 258.25,115.75 260.50,116.50 262.25,117.75 263.50,119.50 264.25,121.75" radius="9.00">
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
    <junction id="v270_220" type="traffic_light" x="270.00" y="220.00" incLanes="v270_240_v270_220_0 v270_240_v270_220_1 r220_v270_220_0 r220_v270_220_1 v270_110_v270_220_0 v270_110_v270_220_1 :v270_220_w1_0 :v270_220_w2_0 :v270_220_w0_0" intLanes=":v270_220_0_0 :v270_220_6_0 :v270_220_7_0 :v270_220_8_0 :v270_220_9_0 :v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0 :v270_220_c2_0" shape="264.50,234.50 275.50,234.50 275.75,231.75 276.50,229.50 277.75,227.75 279.50,226.50 281.75,225.75 284.50,225.50 284.50,214.50 281.75,214.25 279.50,213.50 277.75,212.25 276.50,210.50 275.75,208.25 275.50,205.50 264.50,205.50" radius="9.00">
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
    <junction id="v270_240" type="priority" x="270.00" y="240.00" incLanes="t270_v270_240_0 t270_v270_240_1 v270_220_v270_240_0 v270_220_v270_240_1 v130_240_v270_240_0 v130_240_v270_240_1 :v270_240_w1_0 :v270_240_w2_0 :v270_240_w0_0" intLanes=":v270_240_6_0 :v270_240_1_0 :v270_240_2_0 :v270_240_7_0 :v270_240_4_0 :v270_240_5_0 :v270_240_c0_0 :v270_240_c1_0 :v270_240_c2_0" shape="264.50,254.50 275.50,254.50 275.50,225.50 264.50,225.50 264.25,228.25 263.50,230.50 262.25,232.25 260.50,233.50 258.25,234.25 255.50,234.50 255.50,245.50 258.25,245.75 260.50,246.50 262.25,247.75 263.50,249.50 264.25,251.75" radius="9.00">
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

    <junction id=":b130_6_0" type="internal" x="119.50" y="2.32" incLanes=":b130_0_0" intLanes=":b130_3_0 :b130_c0_0 :b130_c2_0"/>
    <junction id=":b130_7_0" type="internal" x="140.50" y="-1.18" incLanes=":b130_1_0" intLanes=":b130_3_0 :b130_4_0 :b130_5_0 :b130_c0_0 :b130_c1_0"/>
    <junction id=":b130_8_0" type="internal" x="132.32" y="10.50" incLanes=":b130_2_0" intLanes=":b130_5_0 :b130_c0_0 :b130_c1_0"/>
    <junction id=":b130_9_0" type="internal" x="121.51" y="-0.89" incLanes=":b130_5_0 b270_b130_1" intLanes=":b130_1_0 :b130_2_0 :b130_3_0 :b130_c0_0 :b130_c2_0"/>
    <junction id=":b270_6_0" type="internal" x="259.50" y="2.32" incLanes=":b270_0_0" intLanes=":b270_3_0 :b270_c0_0 :b270_c2_0"/>
    <junction id=":b270_7_0" type="internal" x="280.50" y="-1.18" incLanes=":b270_1_0" intLanes=":b270_3_0 :b270_4_0 :b270_5_0 :b270_c0_0 :b270_c1_0"/>
    <junction id=":b270_8_0" type="internal" x="272.32" y="10.50" incLanes=":b270_2_0" intLanes=":b270_5_0 :b270_c0_0 :b270_c1_0"/>
    <junction id=":b270_9_0" type="internal" x="261.51" y="-0.89" incLanes=":b270_5_0 c10_b270_1" intLanes=":b270_1_0 :b270_2_0 :b270_3_0 :b270_c0_0 :b270_c2_0"/>
    <junction id=":l165_6_0" type="internal" x="-0.89" y="173.49" incLanes=":l165_1_0 c00_l165_1" intLanes=":l165_3_0 :l165_4_0 :l165_5_0 :l165_c0_0 :l165_c1_0"/>
    <junction id=":l165_7_0" type="internal" x="2.32" y="175.50" incLanes=":l165_2_0" intLanes=":l165_5_0 :l165_c0_0 :l165_c1_0"/>
    <junction id=":l165_8_0" type="internal" x="-1.18" y="154.50" incLanes=":l165_3_0" intLanes=":l165_0_0 :l165_1_0 :l165_5_0 :l165_c1_0 :l165_c2_0"/>
    <junction id=":l165_9_0" type="internal" x="10.50" y="162.68" incLanes=":l165_4_0" intLanes=":l165_1_0 :l165_c1_0 :l165_c2_0"/>
    <junction id=":r220_6_0" type="internal" x="389.50" y="222.32" incLanes=":r220_0_0" intLanes=":r220_3_0 :r220_c0_0 :r220_c2_0"/>
    <junction id=":r220_7_0" type="internal" x="400.89" y="211.51" incLanes=":r220_3_0 c11_r220_1" intLanes=":r220_0_0 :r220_1_0 :r220_5_0 :r220_c1_0 :r220_c2_0"/>
    <junction id=":r220_8_0" type="internal" x="397.68" y="209.50" incLanes=":r220_4_0" intLanes=":r220_1_0 :r220_c1_0 :r220_c2_0"/>
    <junction id=":r220_9_0" type="internal" x="401.18" y="230.50" incLanes=":r220_5_0" intLanes=":r220_1_0 :r220_2_0 :r220_3_0 :r220_c0_0 :r220_c2_0"/>
    <junction id=":t130_6_0" type="internal" x="138.49" y="330.89" incLanes=":t130_1_0 c01_t130_1" intLanes=":t130_3_0 :t130_4_0 :t130_5_0 :t130_c0_0 :t130_c1_0"/>
    <junction id=":t130_7_0" type="internal" x="140.50" y="327.68" incLanes=":t130_2_0" intLanes=":t130_5_0 :t130_c0_0 :t130_c1_0"/>
    <junction id=":t130_8_0" type="internal" x="119.50" y="331.18" incLanes=":t130_3_0" intLanes=":t130_0_0 :t130_1_0 :t130_5_0 :t130_c1_0 :t130_c2_0"/>
    <junction id=":t130_9_0" type="internal" x="127.68" y="319.50" incLanes=":t130_4_0" intLanes=":t130_1_0 :t130_c1_0 :t130_c2_0"/>
    <junction id=":t270_6_0" type="internal" x="278.49" y="330.89" incLanes=":t270_1_0 t130_t270_1" intLanes=":t270_3_0 :t270_4_0 :t270_5_0 :t270_c0_0 :t270_c1_0"/>
    <junction id=":t270_7_0" type="internal" x="280.50" y="327.68" incLanes=":t270_2_0" intLanes=":t270_5_0 :t270_c0_0 :t270_c1_0"/>
    <junction id=":t270_8_0" type="internal" x="259.50" y="331.18" incLanes=":t270_3_0" intLanes=":t270_0_0 :t270_1_0 :t270_5_0 :t270_c1_0 :t270_c2_0"/>
    <junction id=":t270_9_0" type="internal" x="267.68" y="319.50" incLanes=":t270_4_0" intLanes=":t270_1_0 :t270_c1_0 :t270_c2_0"/>
    <junction id=":v130_110_6_0" type="internal" x="129.11" y="118.49" incLanes=":v130_110_1_0 b130_v130_110_1" intLanes=":v130_110_3_0 :v130_110_4_0 :v130_110_5_0 :v130_110_c0_0 :v130_110_c1_0"/>
    <junction id=":v130_110_7_0" type="internal" x="140.50" y="107.68" incLanes=":v130_110_4_0" intLanes=":v130_110_1_0 :v130_110_c1_0 :v130_110_c2_0"/>
    <junction id=":v130_165_6_0" type="internal" x="119.50" y="167.32" incLanes=":v130_165_0_0" intLanes=":v130_165_3_0 :v130_165_c0_0 :v130_165_c2_0"/>
    <junction id=":v130_165_7_0" type="internal" x="130.89" y="156.51" incLanes=":v130_165_3_0 v130_240_v130_165_1" intLanes=":v130_165_0_0 :v130_165_1_0 :v130_165_5_0 :v130_165_c1_0 :v130_165_c2_0"/>
    <junction id=":v130_165_8_0" type="internal" x="127.68" y="154.50" incLanes=":v130_165_4_0" intLanes=":v130_165_1_0 :v130_165_c1_0 :v130_165_c2_0"/>
    <junction id=":v130_165_9_0" type="internal" x="131.18" y="175.50" incLanes=":v130_165_5_0" intLanes=":v130_165_1_0 :v130_165_2_0 :v130_165_3_0 :v130_165_c0_0 :v130_165_c2_0"/>
    <junction id=":v130_240_6_0" type="internal" x="129.11" y="248.49" incLanes=":v130_240_1_0 v130_165_v130_240_1" intLanes=":v130_240_3_0 :v130_240_4_0 :v130_240_5_0 :v130_240_c0_0 :v130_240_c1_0"/>
    <junction id=":v130_240_7_0" type="internal" x="140.50" y="237.68" incLanes=":v130_240_4_0" intLanes=":v130_240_1_0 :v130_240_c1_0 :v130_240_c2_0"/>
    <junction id=":v270_110_6_0" type="internal" x="259.50" y="112.32" incLanes=":v270_110_0_0" intLanes=":v270_110_3_0 :v270_110_c0_0 :v270_110_c2_0"/>
    <junction id=":v270_110_7_0" type="internal" x="270.89" y="101.51" incLanes=":v270_110_3_0 v270_220_v270_110_1" intLanes=":v270_110_0_0 :v270_110_1_0 :v270_110_5_0 :v270_110_c1_0 :v270_110_c2_0"/>
    <junction id=":v270_220_6_0" type="internal" x="269.12" y="225.55" incLanes=":v270_220_1_0 v270_110_v270_220_1" intLanes=":v270_220_3_0 :v270_220_4_0 :v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0"/>
    <junction id=":v270_220_7_0" type="internal" x="272.95" y="225.90" incLanes=":v270_220_2_0" intLanes=":v270_220_5_0 :v270_220_c0_0 :v270_220_c1_0"/>
    <junction id=":v270_220_8_0" type="internal" x="268.82" y="209.50" incLanes=":v270_220_3_0" intLanes=":v270_220_0_0 :v270_220_1_0 :v270_220_5_0 :v270_220_c1_0 :v270_220_c2_0"/>
    <junction id=":v270_220_9_0" type="internal" x="280.50" y="217.68" incLanes=":v270_220_4_0" intLanes=":v270_220_1_0 :v270_220_c1_0 :v270_220_c2_0"/>
    <junction id=":v270_240_6_0" type="internal" x="259.50" y="242.32" incLanes=":v270_240_0_0" intLanes=":v270_240_3_0 :v270_240_c0_0 :v270_240_c2_0"/>
    <junction id=":v270_240_7_0" type="internal" x="270.88" y="234.45" incLanes=":v270_240_3_0 t270_v270_240_1" intLanes=":v270_240_0_0 :v270_240_1_0 :v270_240_5_0 :v270_240_c1_0 :v270_240_c2_0"/>

    <connection from="b130_b270" to="b270_c10" fromLane="1" toLane="1" via=":b270_4_0" tl="b270" linkIndex="4" dir="s" state="o"/>
    <connection from="b130_b270" to="b270_v270_110" fromLane="1" toLane="1" via=":b270_5_0" tl="b270" linkIndex="5" dir="l" state="o"/>
    <connection from="b130_c00" to="c00.b130.l165" fromLane="1" toLane="1" via=":c00.b130_0_0" dir="s" state="M"/>
    <connection from="b130_v130_110" to="v130_110_v270_110" fromLane="1" toLane="1" via=":v130_110_4_0" dir="r" state="m"/>
    <connection from="b130_v130_110" to="v130_110_v130_165" fromLane="1" toLane="1" via=":v130_110_5_0" dir="s" state="M"/>
    <connection from="b270_b130" to="b130_v130_110" fromLane="1" toLane="1" via=":b130_2_0" tl="b130" linkIndex="2" dir="r" state="o"/>
    <connection from="b270_b130" to="b130_c00" fromLane="1" toLane="1" via=":b130_3_0" tl="b130" linkIndex="3" dir="s" state="o"/>
    <connection from="b270_c10" to="c10.b270.r220" fromLane="1" toLane="1" via=":c10.b270_1_0" dir="s" state="M"/>
    <connection from="b270_v270_110" to="v270_110_v270_220" fromLane="1" toLane="1" via=":v270_110_2_0" dir="s" state="M"/>
    <connection from="b270_v270_110" to="v270_110_v130_110" fromLane="1" toLane="1" via=":v270_110_3_0" dir="l" state="m"/>
    <connection from="c00.b130.l165" to="c00_l165" fromLane="1" toLane="1" via=":c00.l165_1_0" dir="s" state="M"/>
    <connection from="c00.l165.b130" to="c00_b130" fromLane="1" toLane="1" via=":c00.b130_1_0" dir="s" state="M"/>
    <connection from="c00_b130" to="b130_b270" fromLane="1" toLane="1" via=":b130_4_0" tl="b130" linkIndex="4" dir="s" state="o"/>
    <connection from="c00_b130" to="b130_v130_110" fromLane="1" toLane="1" via=":b130_5_0" tl="b130" linkIndex="5" dir="l" state="o"/>
    <connection from="c00_l165" to="l165_v130_165" fromLane="1" toLane="1" via=":l165_4_0" tl="l165" linkIndex="4" dir="r" state="o"/>
    <connection from="c00_l165" to="l165_c01" fromLane="1" toLane="1" via=":l165_5_0" tl="l165" linkIndex="5" dir="s" state="o"/>
    <connection from="c01.l165.t130" to="c01_t130" fromLane="1" toLane="1" via=":c01.t130_1_0" dir="s" state="M"/>
    <connection from="c01.t130.l165" to="c01_l165" fromLane="1" toLane="1" via=":c01.l165_0_0" dir="s" state="M"/>
    <connection from="c01_l165" to="l165_c00" fromLane="1" toLane="1" via=":l165_0_0" tl="l165" linkIndex="0" dir="s" state="o"/>
    <connection from="c01_l165" to="l165_v130_165" fromLane="1" toLane="1" via=":l165_1_0" tl="l165" linkIndex="1" dir="l" state="o"/>
    <connection from="c01_t130" to="t130_v130_240" fromLane="1" toLane="1" via=":t130_4_0" tl="t130" linkIndex="4" dir="r" state="o"/>
    <connection from="c01_t130" to="t130_t270" fromLane="1" toLane="1" via=":t130_5_0" tl="t130" linkIndex="5" dir="s" state="o"/>
    <connection from="c10.b270.r220" to="c10_r220" fromLane="1" toLane="1" via=":c10.r220_1_0" dir="s" state="M"/>
    <connection from="c10.r220.b270" to="c10_b270" fromLane="1" toLane="1" via=":c10.b270_0_0" dir="s" state="M"/>
    <connection from="c10_b270" to="b270_v270_110" fromLane="1" toLane="1" via=":b270_2_0" tl="b270" linkIndex="2" dir="r" state="o"/>
    <connection from="c10_b270" to="b270_b130" fromLane="1" toLane="1" via=":b270_3_0" tl="b270" linkIndex="3" dir="s" state="o"/>
    <connection from="c10_r220" to="r220_c11" fromLane="1" toLane="1" via=":r220_2_0" tl="r220" linkIndex="2" dir="s" state="o"/>
    <connection from="c10_r220" to="r220_v270_220" fromLane="1" toLane="1" via=":r220_3_0" tl="r220" linkIndex="3" dir="l" state="o"/>
    <connection from="c11.r220.t270" to="c11_t270" fromLane="1" toLane="1" via=":c11.t270_0_0" dir="s" state="M"/>
    <connection from="c11.t270.r220" to="c11_r220" fromLane="1" toLane="1" via=":c11.r220_1_0" dir="s" state="M"/>
    <connection from="c11_r220" to="r220_v270_220" fromLane="1" toLane="1" via=":r220_0_0" tl="r220" linkIndex="0" dir="r" state="o"/>
    <connection from="c11_r220" to="r220_c10" fromLane="1" toLane="1" via=":r220_1_0" tl="r220" linkIndex="1" dir="s" state="o"/>
    <connection from="c11_t270" to="t270_t130" fromLane="1" toLane="1" via=":t270_0_0" tl="t270" linkIndex="0" dir="s" state="o"/>
    <connection from="c11_t270" to="t270_v270_240" fromLane="1" toLane="1" via=":t270_1_0" tl="t270" linkIndex="1" dir="l" state="o"/>
    <connection from="l165_c00" to="c00.l165.b130" fromLane="1" toLane="1" via=":c00.l165_0_0" dir="s" state="M"/>
    <connection from="l165_c01" to="c01.l165.t130" fromLane="1" toLane="1" via=":c01.l165_1_0" dir="s" state="M"/>
    <connection from="l165_v130_165" to="v130_165_v130_110" fromLane="1" toLane="1" via=":v130_165_4_0" tl="v130_165" linkIndex="4" dir="r" state="o"/>
    <connection from="l165_v130_165" to="v130_165_v130_240" fromLane="1" toLane="1" via=":v130_165_5_0" tl="v130_165" linkIndex="5" dir="l" state="o"/>
    <connection from="r220_c10" to="c10.r220.b270" fromLane="1" toLane="1" via=":c10.r220_0_0" dir="s" state="M"/>
    <connection from="r220_c11" to="c11.r220.t270" fromLane="1" toLane="1" via=":c11.r220_0_0" dir="s" state="M"/>
    <connection from="r220_v270_220" to="v270_220_v270_240" fromLane="1" toLane="1" via=":v270_220_2_0" tl="v270_220" linkIndex="2" dir="r" state="o"/>
    <connection from="r220_v270_220" to="v270_220_v270_110" fromLane="1" toLane="1" via=":v270_220_3_0" tl="v270_220" linkIndex="3" dir="l" state="o"/>
    <connection from="t130_c01" to="c01.t130.l165" fromLane="1" toLane="1" via=":c01.t130_0_0" dir="s" state="M"/>
    <connection from="t130_t270" to="t270_v270_240" fromLane="1" toLane="1" via=":t270_4_0" tl="t270" linkIndex="4" dir="r" state="o"/>
    <connection from="t130_t270" to="t270_c11" fromLane="1" toLane="1" via=":t270_5_0" tl="t270" linkIndex="5" dir="s" state="o"/>
    <connection from="t130_v130_240" to="v130_240_v130_165" fromLane="1" toLane="1" via=":v130_240_0_0" dir="s" state="M"/>
    <connection from="t130_v130_240" to="v130_240_v270_240" fromLane="1" toLane="1" via=":v130_240_1_0" dir="l" state="m"/>
    <connection from="t270_c11" to="c11.t270.r220" fromLane="1" toLane="1" via=":c11.t270_1_0" dir="s" state="M"/>
    <connection from="t270_t130" to="t130_c01" fromLane="1" toLane="1" via=":t130_0_0" tl="t130" linkIndex="0" dir="s" state="o"/>
    <connection from="t270_t130" to="t130_v130_240" fromLane="1" toLane="1" via=":t130_1_0" tl="t130" linkIndex="1" dir="l" state="o"/>
    <connection from="t270_v270_240" to="v270_240_v130_240" fromLane="1" toLane="1" via=":v270_240_0_0" dir="r" state="m"/>
    <connection from="t270_v270_240" to="v270_240_v270_220" fromLane="1" toLane="1" via=":v270_240_1_0" dir="s" state="M"/>
    <connection from="v130_110_b130" to="b130_c00" fromLane="1" toLane="1" via=":b130_0_0" tl="b130" linkIndex="0" dir="r" state="o"/>
    <connection from="v130_110_b130" to="b130_b270" fromLane="1" toLane="1" via=":b130_1_0" tl="b130" linkIndex="1" dir="l" state="o"/>
    <connection from="v130_110_v130_165" to="v130_165_v130_240" fromLane="1" toLane="1" via=":v130_165_2_0" tl="v130_165" linkIndex="2" dir="s" state="o"/>
    <connection from="v130_110_v130_165" to="v130_165_l165" fromLane="1" toLane="1" via=":v130_165_3_0" tl="v130_165" linkIndex="3" dir="l" state="o"/>
    <connection from="v130_110_v270_110" to="v270_110_b270" fromLane="1" toLane="1" via=":v270_110_4_0" dir="r" state="m"/>
    <connection from="v130_110_v270_110" to="v270_110_v270_220" fromLane="1" toLane="1" via=":v270_110_5_0" dir="l" state="m"/>
    <connection from="v130_165_l165" to="l165_c01" fromLane="1" toLane="1" via=":l165_2_0" tl="l165" linkIndex="2" dir="r" state="o"/>
    <connection from="v130_165_l165" to="l165_c00" fromLane="1" toLane="1" via=":l165_3_0" tl="l165" linkIndex="3" dir="l" state="o"/>
    <connection from="v130_165_v130_110" to="v130_110_b130" fromLane="1" toLane="1" via=":v130_110_0_0" dir="s" state="M"/>
    <connection from="v130_165_v130_110" to="v130_110_v270_110" fromLane="1" toLane="1" via=":v130_110_1_0" dir="l" state="m"/>
    <connection from="v130_165_v130_240" to="v130_240_v270_240" fromLane="1" toLane="1" via=":v130_240_4_0" dir="r" state="m"/>
    <connection from="v130_165_v130_240" to="v130_240_t130" fromLane="1" toLane="1" via=":v130_240_5_0" dir="s" state="M"/>
    <connection from="v130_240_t130" to="t130_t270" fromLane="1" toLane="1" via=":t130_2_0" tl="t130" linkIndex="2" dir="r" state="o"/>
    <connection from="v130_240_t130" to="t130_c01" fromLane="1" toLane="1" via=":t130_3_0" tl="t130" linkIndex="3" dir="l" state="o"/>
    <connection from="v130_240_v130_165" to="v130_165_l165" fromLane="1" toLane="1" via=":v130_165_0_0" tl="v130_165" linkIndex="0" dir="r" state="o"/>
    <connection from="v130_240_v130_165" to="v130_165_v130_110" fromLane="1" toLane="1" via=":v130_165_1_0" tl="v130_165" linkIndex="1" dir="s" state="o"/>
    <connection from="v130_240_v270_240" to="v270_240_v270_220" fromLane="1" toLane="1" via=":v270_240_4_0" dir="r" state="m"/>
    <connection from="v130_240_v270_240" to="v270_240_t270" fromLane="1" toLane="1" via=":v270_240_5_0" dir="l" state="m"/>
    <connection from="v270_110_b270" to="b270_b130" fromLane="1" toLane="1" via=":b270_0_0" tl="b270" linkIndex="0" dir="r" state="o"/>
    <connection from="v270_110_b270" to="b270_c10" fromLane="1" toLane="1" via=":b270_1_0" tl="b270" linkIndex="1" dir="l" state="o"/>
    <connection from="v270_110_v130_110" to="v130_110_v130_165" fromLane="1" toLane="1" via=":v130_110_2_0" dir="r" state="m"/>
    <connection from="v270_110_v130_110" to="v130_110_b130" fromLane="1" toLane="1" via=":v130_110_3_0" dir="l" state="m"/>
    <connection from="v270_110_v270_220" to="v270_220_r220" fromLane="1" toLane="1" via=":v270_220_4_0" tl="v270_220" linkIndex="4" dir="r" state="o"/>
    <connection from="v270_110_v270_220" to="v270_220_v270_240" fromLane="1" toLane="1" via=":v270_220_5_0" tl="v270_220" linkIndex="5" dir="s" state="o"/>
    <connection from="v270_220_r220" to="r220_c10" fromLane="1" toLane="1" via=":r220_4_0" tl="r220" linkIndex="4" dir="r" state="o"/>
    <connection from="v270_220_r220" to="r220_c11" fromLane="1" toLane="1" via=":r220_5_0" tl="r220" linkIndex="5" dir="l" state="o"/>
    <connection from="v270_220_v270_110" to="v270_110_v130_110" fromLane="1" toLane="1" via=":v270_110_0_0" dir="r" state="m"/>
    <connection from="v270_220_v270_110" to="v270_110_b270" fromLane="1" toLane="1" via=":v270_110_1_0" dir="s" state="M"/>
    <connection from="v270_220_v270_240" to="v270_240_t270" fromLane="1" toLane="1" via=":v270_240_2_0" dir="s" state="M"/>
    <connection from="v270_220_v270_240" to="v270_240_v130_240" fromLane="1" toLane="1" via=":v270_240_3_0" dir="l" state="m"/>
    <connection from="v270_240_t270" to="t270_c11" fromLane="1" toLane="1" via=":t270_2_0" tl="t270" linkIndex="2" dir="r" state="o"/>
    <connection from="v270_240_t270" to="t270_t130" fromLane="1" toLane="1" via=":t270_3_0" tl="t270" linkIndex="3" dir="l" state="o"/>
    <connection from="v270_240_v130_240" to="v130_240_t130" fromLane="1" toLane="1" via=":v130_240_2_0" dir="r" state="m"/>
    <connection from="v270_240_v130_240" to="v130_240_v130_165" fromLane="1" toLane="1" via=":v130_240_3_0" dir="l" state="m"/>
    <connection from="v270_240_v270_220" to="v270_220_v270_110" fromLane="1" toLane="1" via=":v270_220_0_0" tl="v270_220" linkIndex="0" dir="s" state="o"/>
    <connection from="v270_240_v270_220" to="v270_220_r220" fromLane="1" toLane="1" via=":v270_220_1_0" tl="v270_220" linkIndex="1" dir="l" state="o"/>

    <connection from=":b130_0" to="b130_c00" fromLane="0" toLane="1" via=":b130_6_0" dir="r" state="m"/>
    <connection from=":b130_6" to="b130_c00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b130_1" to="b130_b270" fromLane="0" toLane="1" via=":b130_7_0" dir="l" state="m"/>
    <connection from=":b130_7" to="b130_b270" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b130_2" to="b130_v130_110" fromLane="0" toLane="1" via=":b130_8_0" dir="r" state="m"/>
    <connection from=":b130_8" to="b130_v130_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b130_3" to="b130_c00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b130_4" to="b130_b270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b130_5" to="b130_v130_110" fromLane="0" toLane="1" via=":b130_9_0" dir="l" state="m"/>
    <connection from=":b130_9" to="b130_v130_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b270_0" to="b270_b130" fromLane="0" toLane="1" via=":b270_6_0" dir="r" state="m"/>
    <connection from=":b270_6" to="b270_b130" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b270_1" to="b270_c10" fromLane="0" toLane="1" via=":b270_7_0" dir="l" state="m"/>
    <connection from=":b270_7" to="b270_c10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b270_2" to="b270_v270_110" fromLane="0" toLane="1" via=":b270_8_0" dir="r" state="m"/>
    <connection from=":b270_8" to="b270_v270_110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b270_3" to="b270_b130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b270_4" to="b270_c10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b270_5" to="b270_v270_110" fromLane="0" toLane="1" via=":b270_9_0" dir="l" state="m"/>
    <connection from=":b270_9" to="b270_v270_110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c00.b130_0" to="c00.b130.l165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c00.b130_1" to="c00_b130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c00.l165_0" to="c00.l165.b130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c00.l165_1" to="c00_l165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c01.l165_0" to="c01_l165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c01.l165_1" to="c01.l165.t130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c01.t130_0" to="c01.t130.l165" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c01.t130_1" to="c01_t130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c10.b270_0" to="c10_b270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c10.b270_1" to="c10.b270.r220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c10.r220_0" to="c10.r220.b270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c10.r220_1" to="c10_r220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c11.r220_0" to="c11.r220.t270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c11.r220_1" to="c11_r220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c11.t270_0" to="c11_t270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c11.t270_1" to="c11.t270.r220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l165_0" to="l165_c00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":l165_1" to="l165_v130_165" fromLane="0" toLane="1" via=":l165_6_0" dir="l" state="m"/>
    <connection from=":l165_6" to="l165_v130_165" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l165_2" to="l165_c01" fromLane="0" toLane="1" via=":l165_7_0" dir="r" state="m"/>
    <connection from=":l165_7" to="l165_c01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l165_3" to="l165_c00" fromLane="0" toLane="1" via=":l165_8_0" dir="l" state="m"/>
    <connection from=":l165_8" to="l165_c00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":l165_4" to="l165_v130_165" fromLane="0" toLane="1" via=":l165_9_0" dir="r" state="m"/>
    <connection from=":l165_9" to="l165_v130_165" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":l165_5" to="l165_c01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r220_0" to="r220_v270_220" fromLane="0" toLane="1" via=":r220_6_0" dir="r" state="m"/>
    <connection from=":r220_6" to="r220_v270_220" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r220_1" to="r220_c10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r220_2" to="r220_c11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r220_3" to="r220_v270_220" fromLane="0" toLane="1" via=":r220_7_0" dir="l" state="m"/>
    <connection from=":r220_7" to="r220_v270_220" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":r220_4" to="r220_c10" fromLane="0" toLane="1" via=":r220_8_0" dir="r" state="m"/>
    <connection from=":r220_8" to="r220_c10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":r220_5" to="r220_c11" fromLane="0" toLane="1" via=":r220_9_0" dir="l" state="m"/>
    <connection from=":r220_9" to="r220_c11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t130_0" to="t130_c01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t130_1" to="t130_v130_240" fromLane="0" toLane="1" via=":t130_6_0" dir="l" state="m"/>
    <connection from=":t130_6" to="t130_v130_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t130_2" to="t130_t270" fromLane="0" toLane="1" via=":t130_7_0" dir="r" state="m"/>
    <connection from=":t130_7" to="t130_t270" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t130_3" to="t130_c01" fromLane="0" toLane="1" via=":t130_8_0" dir="l" state="m"/>
    <connection from=":t130_8" to="t130_c01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t130_4" to="t130_v130_240" fromLane="0" toLane="1" via=":t130_9_0" dir="r" state="m"/>
    <connection from=":t130_9" to="t130_v130_240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t130_5" to="t130_t270" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t270_0" to="t270_t130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":t270_1" to="t270_v270_240" fromLane="0" toLane="1" via=":t270_6_0" dir="l" state="m"/>
    <connection from=":t270_6" to="t270_v270_240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t270_2" to="t270_c11" fromLane="0" toLane="1" via=":t270_7_0" dir="r" state="m"/>
    <connection from=":t270_7" to="t270_c11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":t270_3" to="t270_t130" fromLane="0" toLane="1" via=":t270_8_0" dir="l" state="m"/>
    <connection from=":t270_8" to="t270_t130" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":t270_4" to="t270_v270_240" fromLane="0" toLane="1" via=":t270_9_0" dir="r" state="m"/>
    <connection from=":t270_9" to="t270_v270_240" fromLane="0" toLane="1" dir="r" state="m"/>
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
    <connection from=":b130_w0" to=":b130_c2" fromLane="0" toLane="0" tl="b130" linkIndex="8" dir="s" state="M"/>
    <connection from=":b130_w0" to="b130_c00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_110_b130" to=":b130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_w1" to=":b130_c0" fromLane="0" toLane="0" tl="b130" linkIndex="6" dir="s" state="M"/>
    <connection from=":b130_w1" to="b130_v130_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b270_b130" to=":b130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b130_w2" to=":b130_c1" fromLane="0" toLane="0" tl="b130" linkIndex="7" dir="s" state="M"/>
    <connection from=":b130_w2" to="b130_b270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c00_b130" to=":b130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_c0" to=":b270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_c1" to=":b270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_c2" to=":b270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_w0" to=":b270_c2" fromLane="0" toLane="0" tl="b270" linkIndex="8" dir="s" state="M"/>
    <connection from=":b270_w0" to="b270_b130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_110_b270" to=":b270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_w1" to=":b270_c0" fromLane="0" toLane="0" tl="b270" linkIndex="6" dir="s" state="M"/>
    <connection from=":b270_w1" to="b270_v270_110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c10_b270" to=":b270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b270_w2" to=":b270_c1" fromLane="0" toLane="0" tl="b270" linkIndex="7" dir="s" state="M"/>
    <connection from=":b270_w2" to="b270_c10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b130_b270" to=":b270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00.b130_c0" to=":c00.b130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00.b130_w0" to="c00.b130.l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b130_c00" to=":c00.b130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00.b130_w1" to=":c00.b130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c00.b130_w1" to="c00_b130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c00.l165.b130" to=":c00.b130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00.l165_c0" to=":c00.l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00.l165_w0" to="c00.l165.b130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l165_c00" to=":c00.l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c00.l165_w1" to=":c00.l165_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c00.l165_w1" to="c00_l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c00.b130.l165" to=":c00.l165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01.l165_c0" to=":c01.l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01.l165_w0" to="c01_l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c01.t130.l165" to=":c01.l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01.l165_w1" to=":c01.l165_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c01.l165_w1" to="c01.l165.t130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="l165_c01" to=":c01.l165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01.t130_c0" to=":c01.t130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01.t130_w0" to="c01.t130.l165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t130_c01" to=":c01.t130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c01.t130_w1" to=":c01.t130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c01.t130_w1" to="c01_t130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c01.l165.t130" to=":c01.t130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10.b270_c0" to=":c10.b270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10.b270_w0" to="c10_b270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c10.r220.b270" to=":c10.b270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10.b270_w1" to=":c10.b270_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c10.b270_w1" to="c10.b270.r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b270_c10" to=":c10.b270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10.r220_c0" to=":c10.r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10.r220_w0" to="c10.r220.b270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r220_c10" to=":c10.r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c10.r220_w1" to=":c10.r220_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c10.r220_w1" to="c10_r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c10.b270.r220" to=":c10.r220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11.r220_c0" to=":c11.r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11.r220_w0" to="c11.r220.t270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r220_c11" to=":c11.r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11.r220_w1" to=":c11.r220_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c11.r220_w1" to="c11_r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c11.t270.r220" to=":c11.r220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11.t270_c0" to=":c11.t270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11.t270_w0" to="c11_t270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c11.r220.t270" to=":c11.t270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c11.t270_w1" to=":c11.t270_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c11.t270_w1" to="c11.t270.r220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t270_c11" to=":c11.t270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_c0" to=":l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_c1" to=":l165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_c2" to=":l165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_w0" to=":l165_c2" fromLane="0" toLane="0" tl="l165" linkIndex="8" dir="s" state="M"/>
    <connection from=":l165_w0" to="l165_c00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c01_l165" to=":l165_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_w1" to=":l165_c0" fromLane="0" toLane="0" tl="l165" linkIndex="6" dir="s" state="M"/>
    <connection from=":l165_w1" to="l165_c01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_165_l165" to=":l165_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":l165_w2" to=":l165_c1" fromLane="0" toLane="0" tl="l165" linkIndex="7" dir="s" state="M"/>
    <connection from=":l165_w2" to="l165_v130_165" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c00_l165" to=":l165_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_c0" to=":r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_c1" to=":r220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_c2" to=":r220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_w0" to=":r220_c2" fromLane="0" toLane="0" tl="r220" linkIndex="8" dir="s" state="M"/>
    <connection from=":r220_w0" to="r220_v270_220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c11_r220" to=":r220_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_w1" to=":r220_c0" fromLane="0" toLane="0" tl="r220" linkIndex="6" dir="s" state="M"/>
    <connection from=":r220_w1" to="r220_c11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c10_r220" to=":r220_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r220_w2" to=":r220_c1" fromLane="0" toLane="0" tl="r220" linkIndex="7" dir="s" state="M"/>
    <connection from=":r220_w2" to="r220_c10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_220_r220" to=":r220_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_c0" to=":t130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_c1" to=":t130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_c2" to=":t130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_w0" to=":t130_c2" fromLane="0" toLane="0" tl="t130" linkIndex="8" dir="s" state="M"/>
    <connection from=":t130_w0" to="t130_c01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t270_t130" to=":t130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_w1" to=":t130_c0" fromLane="0" toLane="0" tl="t130" linkIndex="6" dir="s" state="M"/>
    <connection from=":t130_w1" to="t130_t270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v130_240_t130" to=":t130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t130_w2" to=":t130_c1" fromLane="0" toLane="0" tl="t130" linkIndex="7" dir="s" state="M"/>
    <connection from=":t130_w2" to="t130_v130_240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c01_t130" to=":t130_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_c0" to=":t270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_c1" to=":t270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_c2" to=":t270_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_w0" to=":t270_c2" fromLane="0" toLane="0" tl="t270" linkIndex="8" dir="s" state="M"/>
    <connection from=":t270_w0" to="t270_t130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c11_t270" to=":t270_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_w1" to=":t270_c0" fromLane="0" toLane="0" tl="t270" linkIndex="6" dir="s" state="M"/>
    <connection from=":t270_w1" to="t270_c11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="v270_240_t270" to=":t270_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t270_w2" to=":t270_c1" fromLane="0" toLane="0" tl="t270" linkIndex="7" dir="s" state="M"/>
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
