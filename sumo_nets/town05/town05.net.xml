<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,330.00,330.00" origBoundary="0.00,0.00,330.00,330.00" projParameter="!"/>

    <edge id=":bn_0" function="internal">
        <lane id=":bn_0_0" index="0" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="170.20,228.00 159.80,228.00"/>
        <lane id=":bn_0_1" index="1" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="170.20,224.80 159.80,224.80"/>
        <lane id=":bn_0_2" index="2" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="170.20,221.60 159.80,221.60"/>
    </edge>
    <edge id=":bn_3" function="internal">
        <lane id=":bn_3_0" index="0" disallow="pedestrian" speed="9.01" length="2.44" width="3.20" shape="170.20,221.60 167.87,220.86"/>
    </edge>
    <edge id=":bn_11" function="internal">
        <lane id=":bn_11_0" index="0" disallow="pedestrian" speed="9.01" length="15.82" width="3.20" shape="167.87,220.86 167.22,220.65 165.10,217.80 163.83,213.05 163.40,206.40"/>
    </edge>
    <edge id=":bn_4" function="internal">
        <lane id=":bn_4_0" index="0" disallow="pedestrian" speed="5.99" length="7.49" width="3.20" shape="166.60,206.40 166.82,208.85 167.50,210.60 168.62,211.65 170.20,212.00"/>
    </edge>
    <edge id=":bn_5" function="internal">
        <lane id=":bn_5_0" index="0" disallow="pedestrian" speed="9.67" length="21.19" width="3.20" shape="166.60,206.40 166.18,214.45 164.90,220.20 162.77,223.65 159.80,224.80"/>
        <lane id=":bn_5_1" index="1" disallow="pedestrian" speed="9.01" length="18.26" width="3.20" shape="166.60,206.40 166.18,213.05 164.90,217.80 162.77,220.65 159.80,221.60"/>
    </edge>
    <edge id=":bn_7" function="internal">
        <lane id=":bn_7_0" index="0" disallow="pedestrian" speed="5.99" length="3.38" width="3.20" shape="159.80,212.00 161.38,211.65 162.50,210.60 162.58,210.38"/>
    </edge>
    <edge id=":bn_8" function="internal">
        <lane id=":bn_8_0" index="0" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="159.80,212.00 170.20,212.00"/>
        <lane id=":bn_8_1" index="1" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="159.80,215.20 170.20,215.20"/>
        <lane id=":bn_8_2" index="2" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="159.80,218.40 170.20,218.40"/>
    </edge>
    <edge id=":bn_12" function="internal">
        <lane id=":bn_12_0" index="0" disallow="pedestrian" speed="5.99" length="4.10" width="3.20" shape="162.58,210.38 163.18,208.85 163.40,206.40"/>
    </edge>
    <edge id=":bn_c0" function="crossing" crossingEdges="bn_n22 n22_bn">
        <lane id=":bn_c0_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="168.20,210.40 168.20,229.60" outlineShape="170.20,210.30 170.20,229.70 166.20,231.60 170.20,231.60 170.20,229.60 166.20,229.60 166.20,210.40 168.32,208.01 168.42,208.62 168.70,209.40 169.09,209.96 169.59,210.29"/>
    </edge>
    <edge id=":bn_c1" function="crossing" crossingEdges="bn_bs bs_bn">
        <lane id=":bn_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="161.80,208.38,-0.25 168.20,208.38,-0.25" outlineShape="161.70,206.38,-0.25 168.30,206.38,-0.25 170.20,210.40 170.20,208.40 168.21,206.39,-0.25 170.11,210.38,-0.25 159.89,210.38,-0.25 159.80,210.37 160.41,210.29 160.91,209.96 161.30,209.40 161.58,208.62 161.74,207.62"/>
    </edge>
    <edge id=":bn_c2" function="crossing" crossingEdges="bn_n12 n12_bn">
        <lane id=":bn_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="161.80,229.60 161.80,210.40" outlineShape="159.80,229.70 159.80,210.30 160.41,210.29 160.91,209.96 161.30,209.40 161.58,208.62 161.67,208.06 163.80,210.40 163.80,229.60"/>
    </edge>
    <edge id=":bn_w0" function="walkingarea">
        <lane id=":bn_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.37" width="4.00" shape="163.80,229.60 159.80,229.60 159.80,231.60 170.20,231.60 170.20,229.60 166.20,229.60"/>
    </edge>
    <edge id=":bn_w1" function="walkingarea">
        <lane id=":bn_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="170.20,210.40 170.20,208.40 168.20,206.38,-0.25 168.26,207.62 168.42,208.62 168.70,209.40 169.09,209.96 169.59,210.29"/>
    </edge>
    <edge id=":bn_w2" function="walkingarea">
        <lane id=":bn_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="161.80,206.38,-0.25 159.80,208.40 159.80,210.40 160.41,210.29 160.91,209.96 161.30,209.40 161.58,208.62 161.74,207.62"/>
    </edge>
    <edge id=":bs_0" function="internal">
        <lane id=":bs_0_0" index="0" disallow="pedestrian" speed="5.99" length="7.49" width="3.20" shape="163.40,10.40 163.18,7.95 162.50,6.20 161.38,5.15 159.80,4.80"/>
    </edge>
    <edge id=":bs_1" function="internal">
        <lane id=":bs_1_0" index="0" disallow="pedestrian" speed="8.31" length="15.39" width="3.20" shape="163.40,10.40 163.82,5.15 165.10,1.40 167.23,-0.85 170.20,-1.60"/>
    </edge>
    <edge id=":bs_2" function="internal">
        <lane id=":bs_2_0" index="0" disallow="pedestrian" speed="5.99" length="3.38" width="3.20" shape="170.20,4.80 168.62,5.15 167.50,6.20 167.42,6.41"/>
    </edge>
    <edge id=":bs_3" function="internal">
        <lane id=":bs_3_0" index="0" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="170.20,4.80 159.80,4.80"/>
        <lane id=":bs_3_1" index="1" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="170.20,1.60 159.80,1.60"/>
    </edge>
    <edge id=":bs_8" function="internal">
        <lane id=":bs_8_0" index="0" disallow="pedestrian" speed="5.99" length="4.11" width="3.20" shape="167.42,6.41 166.82,7.95 166.60,10.40"/>
    </edge>
    <edge id=":bs_5" function="internal">
        <lane id=":bs_5_0" index="0" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="159.80,-4.80 170.20,-4.80"/>
        <lane id=":bs_5_1" index="1" disallow="pedestrian" speed="11.11" length="10.40" width="3.20" shape="159.80,-1.60 170.20,-1.60"/>
    </edge>
    <edge id=":bs_7" function="internal">
        <lane id=":bs_7_0" index="0" disallow="pedestrian" speed="8.31" length="2.86" width="3.20" shape="159.80,-1.60 162.58,-0.90"/>
    </edge>
    <edge id=":bs_9" function="internal">
        <lane id=":bs_9_0" index="0" disallow="pedestrian" speed="8.31" length="12.53" width="3.20" shape="162.58,-0.90 162.78,-0.85 164.90,1.40 166.18,5.15 166.60,10.40"/>
    </edge>
    <edge id=":bs_c0" function="crossing" crossingEdges="bs_bn bn_bs">
        <lane id=":bs_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="168.20,8.41,-0.24 161.80,8.41,-0.24" outlineShape="168.30,10.41,-0.24 161.70,10.41,-0.24 159.80,6.40 159.80,8.40 161.79,10.41,-0.24 159.88,6.41,-0.24 170.12,6.41,-0.24 170.20,6.42 169.59,6.51 169.09,6.84 168.70,7.40 168.42,8.18 168.26,9.18"/>
    </edge>
    <edge id=":bs_c1" function="crossing" crossingEdges="bs_n20 n20_bs">
        <lane id=":bs_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="168.20,-6.40 168.20,6.40" outlineShape="170.20,-6.50 170.20,6.50 169.59,6.51 169.09,6.84 168.70,7.40 168.42,8.18 168.33,8.74 166.20,6.40 166.20,-6.40"/>
    </edge>
    <edge id=":bs_c2" function="crossing" crossingEdges="bs_n10 n10_bs">
        <lane id=":bs_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="161.80,6.40 161.80,-6.40" outlineShape="159.80,6.50 159.80,-6.50 163.80,-8.40 159.80,-8.40 159.80,-6.40 163.80,-6.40 163.80,6.40 161.68,8.79 161.58,8.18 161.30,7.40 160.91,6.84 160.41,6.51"/>
    </edge>
    <edge id=":bs_w0" function="walkingarea">
        <lane id=":bs_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="168.20,10.41,-0.24 170.20,8.40 170.20,6.40 169.59,6.51 169.09,6.84 168.70,7.40 168.42,8.18 168.26,9.18"/>
    </edge>
    <edge id=":bs_w1" function="walkingarea">
        <lane id=":bs_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.37" width="4.00" shape="166.20,-6.40 170.20,-6.40 170.20,-8.40 159.80,-8.40 159.80,-6.40 163.80,-6.40"/>
    </edge>
    <edge id=":bs_w2" function="walkingarea">
        <lane id=":bs_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="159.80,6.40 159.80,8.40 161.80,10.41,-0.24 161.74,9.18 161.58,8.18 161.30,7.40 160.91,6.84 160.41,6.51"/>
    </edge>
    <edge id=":n00_0" function="internal">
        <lane id=":n00_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="-4.80,8.40 -3.97,2.62 -1.50,-1.50 2.63,-3.98 8.40,-4.80"/>
        <lane id=":n00_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="-1.60,8.40 -0.97,4.02 0.90,0.90 4.03,-0.98 8.40,-1.60"/>
    </edge>
    <edge id=":n00_2" function="internal">
        <lane id=":n00_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="8.40,4.80 6.83,5.02 5.70,5.70 5.02,6.82 4.80,8.40"/>
        <lane id=":n00_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" width="3.20" shape="8.40,1.60 5.42,2.02 3.30,3.30 2.64,4.40"/>
    </edge>
    <edge id=":n00_4" function="internal">
        <lane id=":n00_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" width="3.20" shape="2.64,4.40 2.02,5.42 1.60,8.40"/>
    </edge>
    <edge id=":n00_c0" function="crossing" crossingEdges="n00_n01 n01_n00">
        <lane id=":n00_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,6.40 -6.40,6.40" outlineShape="6.50,8.40 -6.50,8.40 -8.04,4.40 -8.40,8.40 -6.40,8.40 -6.40,4.40 6.40,4.40 8.40,6.40 7.79,6.46 7.29,6.62 6.90,6.90 6.62,7.29 6.46,7.79"/>
    </edge>
    <edge id=":n00_w0" function="walkingarea">
        <lane id=":n00_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="8.40,-6.40 8.40,-8.40 3.27,-7.93 -0.93,-6.53 -4.20,-4.20 -6.53,-0.93 -7.93,3.27 -8.40,8.40 -6.40,8.40 -5.99,3.88 -4.76,0.18 -2.70,-2.70 0.18,-4.76 3.88,-5.99"/>
    </edge>
    <edge id=":n00_w1" function="walkingarea">
        <lane id=":n00_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="6.40,8.40 8.40,8.40 8.40,6.40 7.79,6.46 7.29,6.62 6.90,6.90 6.62,7.29 6.46,7.79"/>
    </edge>
    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="-4.80,123.60 -4.80,96.40"/>
        <lane id=":n01_0_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="-1.60,123.60 -1.60,96.40"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" disallow="pedestrian" speed="10.41" length="24.73" width="3.20" shape="-1.60,123.60 -0.85,115.55 1.40,109.80 5.15,106.35 10.40,105.20"/>
        <lane id=":n01_2_1" index="1" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="-1.60,123.60 -0.85,116.95 1.40,112.20 5.15,109.35 10.40,108.40"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="10.40,118.00 7.95,118.35 6.20,119.40 6.08,119.60"/>
        <lane id=":n01_4_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="10.40,114.80 6.55,115.35 3.80,117.00 2.24,119.60"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="10.40,111.60 5.15,110.65 1.40,107.80 -0.85,103.05 -1.60,96.40"/>
    </edge>
    <edge id=":n01_11" function="internal">
        <lane id=":n01_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="6.08,119.60 5.15,121.15 4.80,123.60"/>
        <lane id=":n01_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="2.24,119.60 2.15,119.75 1.60,123.60"/>
    </edge>
    <edge id=":n01_7" function="internal">
        <lane id=":n01_7_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="4.80,96.40 5.15,98.85 6.20,100.60 7.95,101.65 10.40,102.00"/>
        <lane id=":n01_7_1" index="1" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="1.60,96.40 2.15,100.25 3.80,103.00 6.55,104.65 10.40,105.20"/>
    </edge>
    <edge id=":n01_9" function="internal">
        <lane id=":n01_9_0" index="0" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="1.60,96.40 2.10,104.50 3.20,110.00 4.30,115.50 4.80,123.60"/>
        <lane id=":n01_9_1" index="1" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="1.60,96.40 1.60,123.60"/>
    </edge>
    <edge id=":n01_c0" function="crossing" crossingEdges="n01_n02 n02_n01">
        <lane id=":n01_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,121.60 -6.40,121.60" outlineShape="6.50,123.60 -6.50,123.60 -6.40,119.60 10.40,119.60 9.18,119.71 8.18,120.04 7.40,120.60 6.84,121.38 6.51,122.38"/>
    </edge>
    <edge id=":n01_c1" function="crossing" crossingEdges="n01_n11 n11_n01">
        <lane id=":n01_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="8.40,100.40 8.40,119.60" outlineShape="10.40,100.30 10.40,119.70 9.18,119.71 8.18,120.04 7.40,120.60 6.84,121.38 6.73,121.71 6.40,119.60 6.40,100.40 6.73,98.29 6.84,98.62 7.40,99.40 8.18,99.96 9.18,100.29"/>
    </edge>
    <edge id=":n01_c2" function="crossing" crossingEdges="n01_n00 n00_n01">
        <lane id=":n01_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,98.40 6.40,98.40" outlineShape="-6.50,96.40 6.50,96.40 10.40,100.40 10.40,98.40 8.40,96.40 6.40,96.40 10.40,100.40 -6.40,100.40"/>
    </edge>
    <edge id=":n01_w0" function="walkingarea">
        <lane id=":n01_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.55" width="4.00" shape="-6.40,100.40 -6.40,96.40 -8.40,96.40 -8.40,123.60 -6.40,123.60 -6.40,119.60"/>
    </edge>
    <edge id=":n01_w1" function="walkingarea">
        <lane id=":n01_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="6.40,123.60 8.40,123.60 10.40,121.60 10.40,119.60 9.18,119.71 8.18,120.04 7.40,120.60 6.84,121.38 6.51,122.38"/>
    </edge>
    <edge id=":n01_w2" function="walkingarea">
        <lane id=":n01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="10.40,100.40 10.40,98.40 8.40,96.40 6.40,96.40 6.51,97.62 6.84,98.62 7.40,99.40 8.18,99.96 9.18,100.29"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="-4.80,233.60 -4.80,206.40"/>
        <lane id=":n02_0_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="-1.60,233.60 -1.60,206.40"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" disallow="pedestrian" speed="10.41" length="24.73" width="3.20" shape="-1.60,233.60 -0.85,225.55 1.40,219.80 5.15,216.35 10.40,215.20"/>
        <lane id=":n02_2_1" index="1" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="-1.60,233.60 -0.85,226.95 1.40,222.20 5.15,219.35 10.40,218.40"/>
    </edge>
    <edge id=":n02_4" function="internal">
        <lane id=":n02_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="10.40,228.00 7.95,228.35 6.20,229.40 6.08,229.60"/>
        <lane id=":n02_4_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="10.40,224.80 6.55,225.35 3.80,227.00 2.24,229.60"/>
    </edge>
    <edge id=":n02_6" function="internal">
        <lane id=":n02_6_0" index="0" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="10.40,221.60 5.15,220.65 1.40,217.80 -0.85,213.05 -1.60,206.40"/>
    </edge>
    <edge id=":n02_11" function="internal">
        <lane id=":n02_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="6.08,229.60 5.15,231.15 4.80,233.60"/>
        <lane id=":n02_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="2.24,229.60 2.15,229.75 1.60,233.60"/>
    </edge>
    <edge id=":n02_7" function="internal">
        <lane id=":n02_7_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="4.80,206.40 5.15,208.85 6.20,210.60 7.95,211.65 10.40,212.00"/>
        <lane id=":n02_7_1" index="1" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="1.60,206.40 2.15,210.25 3.80,213.00 6.55,214.65 10.40,215.20"/>
    </edge>
    <edge id=":n02_9" function="internal">
        <lane id=":n02_9_0" index="0" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="1.60,206.40 2.10,214.50 3.20,220.00 4.30,225.50 4.80,233.60"/>
        <lane id=":n02_9_1" index="1" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="1.60,206.40 1.60,233.60"/>
    </edge>
    <edge id=":n02_c0" function="crossing" crossingEdges="n02_n03 n03_n02">
        <lane id=":n02_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,231.60 -6.40,231.60" outlineShape="6.50,233.60 -6.50,233.60 -6.40,229.60 10.40,229.60 9.18,229.71 8.18,230.04 7.40,230.60 6.84,231.38 6.51,232.38"/>
    </edge>
    <edge id=":n02_c1" function="crossing" crossingEdges="n02_n12 n12_n02">
        <lane id=":n02_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="8.40,210.40 8.40,229.60" outlineShape="10.40,210.30 10.40,229.70 9.18,229.71 8.18,230.04 7.40,230.60 6.84,231.38 6.73,231.71 6.40,229.60 6.40,210.40 6.73,208.29 6.84,208.62 7.40,209.40 8.18,209.96 9.18,210.29"/>
    </edge>
    <edge id=":n02_c2" function="crossing" crossingEdges="n02_n01 n01_n02">
        <lane id=":n02_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,208.40 6.40,208.40" outlineShape="-6.50,206.40 6.50,206.40 10.40,210.40 10.40,208.40 8.40,206.40 6.40,206.40 10.40,210.40 -6.40,210.40"/>
    </edge>
    <edge id=":n02_w0" function="walkingarea">
        <lane id=":n02_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.55" width="4.00" shape="-6.40,210.40 -6.40,206.40 -8.40,206.40 -8.40,233.60 -6.40,233.60 -6.40,229.60"/>
    </edge>
    <edge id=":n02_w1" function="walkingarea">
        <lane id=":n02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="6.40,233.60 8.40,233.60 10.40,231.60 10.40,229.60 9.18,229.71 8.18,230.04 7.40,230.60 6.84,231.38 6.51,232.38"/>
    </edge>
    <edge id=":n02_w2" function="walkingarea">
        <lane id=":n02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="10.40,210.40 10.40,208.40 8.40,206.40 6.40,206.40 6.51,207.62 6.84,208.62 7.40,209.40 8.18,209.96 9.18,210.29"/>
    </edge>
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="8.40,334.80 2.63,333.98 -1.50,331.50 -3.97,327.38 -4.80,321.60"/>
        <lane id=":n03_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="8.40,331.60 4.03,330.98 0.90,329.10 -0.97,325.98 -1.60,321.60"/>
    </edge>
    <edge id=":n03_2" function="internal">
        <lane id=":n03_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="4.80,321.60 5.03,323.18 5.70,324.30 6.83,324.97 8.40,325.20"/>
        <lane id=":n03_2_1" index="1" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="1.60,321.60 2.03,324.57 3.30,326.70 5.43,327.98 8.40,328.40"/>
    </edge>
    <edge id=":n03_c0" function="crossing" crossingEdges="n03_n13 n13_n03">
        <lane id=":n03_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,323.60 6.40,336.40" outlineShape="8.40,323.60 8.40,336.50 4.40,338.04 8.40,338.40 8.40,336.60 4.40,336.40 4.40,323.60 6.40,321.60 6.46,322.21 6.62,322.71 6.90,323.10 7.29,323.38 7.79,323.54"/>
    </edge>
    <edge id=":n03_w0" function="walkingarea">
        <lane id=":n03_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="-6.40,321.60 -8.40,321.60 -7.93,326.73 -6.53,330.93 -4.20,334.20 -0.93,336.53 3.27,337.93 8.40,338.40 8.40,336.40 3.88,335.99 0.18,334.76 -2.70,332.70 -4.76,329.82 -5.99,326.12"/>
    </edge>
    <edge id=":n03_w1" function="walkingarea">
        <lane id=":n03_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="8.40,323.60 8.40,321.60 6.40,321.60 6.46,322.21 6.62,322.71 6.90,323.10 7.29,323.38 7.79,323.54"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="105.20,10.40 104.85,7.95 103.80,6.20 102.05,5.15 99.60,4.80"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="108.40,10.40 109.15,5.15 111.40,1.40 115.15,-0.85 120.40,-1.60"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="120.40,4.80 117.95,5.15 116.20,6.20 116.08,6.40"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,4.80 99.60,4.80"/>
        <lane id=":n10_3_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,1.60 99.60,1.60"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="116.08,6.40 115.15,7.95 114.80,10.40"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,-4.80 120.40,-4.80"/>
        <lane id=":n10_5_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,-1.60 120.40,-1.60"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="99.60,-1.60 104.56,-0.89"/>
    </edge>
    <edge id=":n10_9" function="internal">
        <lane id=":n10_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="104.56,-0.89 104.85,-0.85 108.60,1.40 110.85,5.15 111.60,10.40"/>
    </edge>
    <edge id=":n10_c0" function="crossing" crossingEdges="n10_n11 n11_n10">
        <lane id=":n10_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="116.40,8.40 103.60,8.40" outlineShape="116.50,10.40 103.50,10.40 103.49,9.18 103.16,8.18 102.60,7.40 101.82,6.84 101.49,6.73 103.60,6.40 116.40,6.40 118.51,6.73 118.18,6.84 117.40,7.40 116.84,8.18 116.51,9.18"/>
    </edge>
    <edge id=":n10_c1" function="crossing" crossingEdges="n10_bs bs_n10">
        <lane id=":n10_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="118.40,-6.40 118.40,6.40" outlineShape="120.40,-6.50 120.40,6.50 116.40,10.40 118.40,10.40 120.40,8.40 120.40,6.40 116.40,10.40 116.40,-6.40"/>
    </edge>
    <edge id=":n10_c2" function="crossing" crossingEdges="n10_n00 n00_n10">
        <lane id=":n10_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="101.60,6.40 101.60,-6.40" outlineShape="99.60,6.50 99.60,-6.50 103.60,-6.40 103.60,10.40 103.49,9.18 103.16,8.18 102.60,7.40 101.82,6.84 100.82,6.51"/>
    </edge>
    <edge id=":n10_w0" function="walkingarea">
        <lane id=":n10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="99.60,6.40 99.60,8.40 101.60,10.40 103.60,10.40 103.49,9.18 103.16,8.18 102.60,7.40 101.82,6.84 100.82,6.51"/>
    </edge>
    <edge id=":n10_w1" function="walkingarea">
        <lane id=":n10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="116.40,10.40 118.40,10.40 120.40,8.40 120.40,6.40 119.18,6.51 118.18,6.84 117.40,7.40 116.84,8.18 116.51,9.18"/>
    </edge>
    <edge id=":n10_w2" function="walkingarea">
        <lane id=":n10_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="116.40,-6.40 120.40,-6.40 120.40,-8.40 99.60,-8.40 99.60,-6.40 103.60,-6.40"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="105.20,123.60 104.85,121.15 103.80,119.40 103.60,119.28"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="105.20,123.60 105.20,96.40"/>
        <lane id=":n11_1_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="108.40,123.60 108.40,96.40"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="108.40,123.60 109.11,117.34"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.60,119.28 102.05,118.35 99.60,118.00"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="109.11,117.34 109.15,116.95 111.40,112.20 115.15,109.35 120.40,108.40"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="120.40,118.00 117.95,118.35 116.20,119.40 116.08,119.60"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,118.00 99.60,118.00"/>
        <lane id=":n11_5_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,114.80 99.60,114.80"/>
        <lane id=":n11_5_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,111.60 99.60,111.60"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="120.40,111.60 116.45,110.89"/>
    </edge>
    <edge id=":n11_20" function="internal">
        <lane id=":n11_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="116.08,119.60 115.15,121.15 114.80,123.60"/>
    </edge>
    <edge id=":n11_21" function="internal">
        <lane id=":n11_21_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="116.45,110.89 115.15,110.65 111.40,107.80 109.15,103.05 108.40,96.40"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="114.80,96.40 115.15,98.85 116.20,100.60 116.40,100.72"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="114.80,96.40 114.80,123.60"/>
        <lane id=":n11_10_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="111.60,96.40 111.60,123.60"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="111.60,96.40 110.89,102.66"/>
    </edge>
    <edge id=":n11_22" function="internal">
        <lane id=":n11_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="116.40,100.72 117.95,101.65 120.40,102.00"/>
    </edge>
    <edge id=":n11_23" function="internal">
        <lane id=":n11_23_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="110.89,102.66 110.85,103.05 108.60,107.80 104.85,110.65 99.60,111.60"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="99.60,102.00 102.05,101.65 103.80,100.60 103.92,100.40"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,102.00 120.40,102.00"/>
        <lane id=":n11_14_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,105.20 120.40,105.20"/>
        <lane id=":n11_14_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,108.40 120.40,108.40"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="99.60,108.40 103.55,109.11"/>
    </edge>
    <edge id=":n11_24" function="internal">
        <lane id=":n11_24_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.92,100.40 104.85,98.85 105.20,96.40"/>
    </edge>
    <edge id=":n11_25" function="internal">
        <lane id=":n11_25_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="103.55,109.11 104.85,109.35 108.60,112.20 110.85,116.95 111.60,123.60"/>
    </edge>
    <edge id=":n11_c0" function="crossing" crossingEdges="n11_n12 n12_n11">
        <lane id=":n11_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="116.40,121.60 103.60,121.60" outlineShape="116.50,123.60 103.50,123.60 103.49,122.38 103.16,121.38 102.60,120.60 101.82,120.04 101.49,119.93 103.60,119.60 116.40,119.60 118.51,119.93 118.18,120.04 117.40,120.60 116.84,121.38 116.51,122.38"/>
    </edge>
    <edge id=":n11_c1" function="crossing" crossingEdges="n11_n21 n21_n11">
        <lane id=":n11_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="118.40,100.40 118.40,119.60" outlineShape="120.40,100.30 120.40,119.70 116.40,123.60 118.40,123.60 120.40,121.60 120.40,119.60 116.40,123.60 116.40,96.40 116.51,97.62 116.84,98.62 117.40,99.40 118.18,99.96 119.18,100.29"/>
    </edge>
    <edge id=":n11_c2" function="crossing" crossingEdges="n11_n10 n10_n11">
        <lane id=":n11_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="103.60,98.40 116.40,98.40" outlineShape="103.50,96.40 116.50,96.40 116.51,97.62 116.84,98.62 117.40,99.40 118.18,99.96 118.51,100.07 116.40,100.40 103.60,100.40 101.49,100.07 101.82,99.96 102.60,99.40 103.16,98.62 103.49,97.62"/>
    </edge>
    <edge id=":n11_c3" function="crossing" crossingEdges="n11_n01 n01_n11">
        <lane id=":n11_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="101.60,119.60 101.60,100.40" outlineShape="99.60,119.70 99.60,100.30 103.60,96.40 101.60,96.40 99.60,98.40 99.60,100.40 103.60,96.40 103.60,123.60 103.49,122.38 103.16,121.38 102.60,120.60 101.82,120.04 100.82,119.71"/>
    </edge>
    <edge id=":n11_w0" function="walkingarea">
        <lane id=":n11_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="99.60,119.60 99.60,121.60 101.60,123.60 103.60,123.60 103.49,122.38 103.16,121.38 102.60,120.60 101.82,120.04 100.82,119.71"/>
    </edge>
    <edge id=":n11_w1" function="walkingarea">
        <lane id=":n11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="116.40,123.60 118.40,123.60 120.40,121.60 120.40,119.60 119.18,119.71 118.18,120.04 117.40,120.60 116.84,121.38 116.51,122.38"/>
    </edge>
    <edge id=":n11_w2" function="walkingarea">
        <lane id=":n11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="120.40,100.40 120.40,98.40 118.40,96.40 116.40,96.40 116.51,97.62 116.84,98.62 117.40,99.40 118.18,99.96 119.18,100.29"/>
    </edge>
    <edge id=":n11_w3" function="walkingarea">
        <lane id=":n11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.60,96.40 101.60,96.40 99.60,98.40 99.60,100.40 100.82,100.29 101.82,99.96 102.60,99.40 103.16,98.62 103.49,97.62"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="105.20,233.60 104.85,231.15 103.80,229.40 103.60,229.28"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="105.20,233.60 105.20,206.40"/>
        <lane id=":n12_1_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="108.40,233.60 108.40,206.40"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="108.40,233.60 109.11,227.34"/>
    </edge>
    <edge id=":n12_18" function="internal">
        <lane id=":n12_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.60,229.28 102.05,228.35 99.60,228.00"/>
    </edge>
    <edge id=":n12_19" function="internal">
        <lane id=":n12_19_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="109.11,227.34 109.15,226.95 111.40,222.20 115.15,219.35 120.40,218.40"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="120.40,228.00 117.95,228.35 116.20,229.40 116.08,229.60"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,228.00 99.60,228.00"/>
        <lane id=":n12_5_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,224.80 99.60,224.80"/>
        <lane id=":n12_5_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,221.60 99.60,221.60"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="120.40,221.60 116.45,220.89"/>
    </edge>
    <edge id=":n12_20" function="internal">
        <lane id=":n12_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="116.08,229.60 115.15,231.15 114.80,233.60"/>
    </edge>
    <edge id=":n12_21" function="internal">
        <lane id=":n12_21_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="116.45,220.89 115.15,220.65 111.40,217.80 109.15,213.05 108.40,206.40"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="114.80,206.40 115.15,208.85 116.20,210.60 116.40,210.72"/>
    </edge>
    <edge id=":n12_10" function="internal">
        <lane id=":n12_10_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="114.80,206.40 114.80,233.60"/>
        <lane id=":n12_10_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="111.60,206.40 111.60,233.60"/>
    </edge>
    <edge id=":n12_12" function="internal">
        <lane id=":n12_12_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="111.60,206.40 110.89,212.66"/>
    </edge>
    <edge id=":n12_22" function="internal">
        <lane id=":n12_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="116.40,210.72 117.95,211.65 120.40,212.00"/>
    </edge>
    <edge id=":n12_23" function="internal">
        <lane id=":n12_23_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="110.89,212.66 110.85,213.05 108.60,217.80 104.85,220.65 99.60,221.60"/>
    </edge>
    <edge id=":n12_13" function="internal">
        <lane id=":n12_13_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="99.60,212.00 102.05,211.65 103.80,210.60 103.92,210.40"/>
    </edge>
    <edge id=":n12_14" function="internal">
        <lane id=":n12_14_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,212.00 120.40,212.00"/>
        <lane id=":n12_14_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,215.20 120.40,215.20"/>
        <lane id=":n12_14_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,218.40 120.40,218.40"/>
    </edge>
    <edge id=":n12_17" function="internal">
        <lane id=":n12_17_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="99.60,218.40 103.55,219.11"/>
    </edge>
    <edge id=":n12_24" function="internal">
        <lane id=":n12_24_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.92,210.40 104.85,208.85 105.20,206.40"/>
    </edge>
    <edge id=":n12_25" function="internal">
        <lane id=":n12_25_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="103.55,219.11 104.85,219.35 108.60,222.20 110.85,226.95 111.60,233.60"/>
    </edge>
    <edge id=":n12_c0" function="crossing" crossingEdges="n12_n13 n13_n12">
        <lane id=":n12_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="116.40,231.60 103.60,231.60" outlineShape="116.50,233.60 103.50,233.60 103.49,232.38 103.16,231.38 102.60,230.60 101.82,230.04 101.49,229.93 103.60,229.60 116.40,229.60 118.51,229.93 118.18,230.04 117.40,230.60 116.84,231.38 116.51,232.38"/>
    </edge>
    <edge id=":n12_c1" function="crossing" crossingEdges="n12_bn bn_n12">
        <lane id=":n12_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="118.40,210.40 118.40,229.60" outlineShape="120.40,210.30 120.40,229.70 116.40,233.60 118.40,233.60 120.40,231.60 120.40,229.60 116.40,233.60 116.40,206.40 116.51,207.62 116.84,208.62 117.40,209.40 118.18,209.96 119.18,210.29"/>
    </edge>
    <edge id=":n12_c2" function="crossing" crossingEdges="n12_n11 n11_n12">
        <lane id=":n12_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="103.60,208.40 116.40,208.40" outlineShape="103.50,206.40 116.50,206.40 116.51,207.62 116.84,208.62 117.40,209.40 118.18,209.96 118.51,210.07 116.40,210.40 103.60,210.40 101.49,210.07 101.82,209.96 102.60,209.40 103.16,208.62 103.49,207.62"/>
    </edge>
    <edge id=":n12_c3" function="crossing" crossingEdges="n12_n02 n02_n12">
        <lane id=":n12_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="101.60,229.60 101.60,210.40" outlineShape="99.60,229.70 99.60,210.30 103.60,206.40 101.60,206.40 99.60,208.40 99.60,210.40 103.60,206.40 103.60,233.60 103.49,232.38 103.16,231.38 102.60,230.60 101.82,230.04 100.82,229.71"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="99.60,229.60 99.60,231.60 101.60,233.60 103.60,233.60 103.49,232.38 103.16,231.38 102.60,230.60 101.82,230.04 100.82,229.71"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="116.40,233.60 118.40,233.60 120.40,231.60 120.40,229.60 119.18,229.71 118.18,230.04 117.40,230.60 116.84,231.38 116.51,232.38"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="120.40,210.40 120.40,208.40 118.40,206.40 116.40,206.40 116.51,207.62 116.84,208.62 117.40,209.40 118.18,209.96 119.18,210.29"/>
    </edge>
    <edge id=":n12_w3" function="walkingarea">
        <lane id=":n12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.60,206.40 101.60,206.40 99.60,208.40 99.60,210.40 100.82,210.29 101.82,209.96 102.60,209.40 103.16,208.62 103.49,207.62"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,334.80 99.60,334.80"/>
        <lane id=":n13_0_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="120.40,331.60 99.60,331.60"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="120.40,331.60 115.44,330.89"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="115.44,330.89 115.15,330.85 111.40,328.60 109.15,324.85 108.40,319.60"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="114.80,319.60 115.15,322.05 116.20,323.80 117.95,324.85 120.40,325.20"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="111.60,319.60 110.85,324.85 108.60,328.60 104.85,330.85 99.60,331.60"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="99.60,325.20 102.05,324.85 103.80,323.80 103.92,323.60"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,325.20 120.40,325.20"/>
        <lane id=":n13_6_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="99.60,328.40 120.40,328.40"/>
    </edge>
    <edge id=":n13_9" function="internal">
        <lane id=":n13_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.92,323.60 104.85,322.05 105.20,319.60"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="n13_n23 n23_n13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="118.40,323.60 118.40,336.40" outlineShape="120.40,323.60 120.40,336.40 116.40,336.40 116.40,319.60 116.51,320.82 116.84,321.82 117.40,322.60 118.18,323.16 119.18,323.49"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="n13_n12 n12_n13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="103.60,321.60 116.40,321.60" outlineShape="103.50,319.60 116.50,319.60 116.51,320.82 116.84,321.82 117.40,322.60 118.18,323.16 118.51,323.27 116.40,323.60 103.60,323.60 101.49,323.27 101.82,323.16 102.60,322.60 103.16,321.82 103.49,320.82"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="n13_n03 n03_n13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="101.60,336.40 101.60,323.60" outlineShape="99.60,336.40 99.60,323.60 103.60,319.60 101.60,319.60 99.60,321.60 99.60,323.60 103.60,319.60 103.60,336.40"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="103.60,336.40 99.60,336.40 99.60,338.40 120.40,338.40 120.40,336.40 116.40,336.40"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="120.40,323.60 120.40,321.60 118.40,319.60 116.40,319.60 116.51,320.82 116.84,321.82 117.40,322.60 118.18,323.16 119.18,323.49"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.60,319.60 101.60,319.60 99.60,321.60 99.60,323.60 100.82,323.49 101.82,323.16 102.60,322.60 103.16,321.82 103.49,320.82"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="215.20,10.40 214.85,7.95 213.80,6.20 212.05,5.15 209.60,4.80"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="218.40,10.40 219.15,5.15 221.40,1.40 225.15,-0.85 230.40,-1.60"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="230.40,4.80 227.95,5.15 226.20,6.20 226.08,6.40"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,4.80 209.60,4.80"/>
        <lane id=":n20_3_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,1.60 209.60,1.60"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="226.08,6.40 225.15,7.95 224.80,10.40"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,-4.80 230.40,-4.80"/>
        <lane id=":n20_5_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,-1.60 230.40,-1.60"/>
    </edge>
    <edge id=":n20_7" function="internal">
        <lane id=":n20_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="209.60,-1.60 214.56,-0.89"/>
    </edge>
    <edge id=":n20_9" function="internal">
        <lane id=":n20_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="214.56,-0.89 214.85,-0.85 218.60,1.40 220.85,5.15 221.60,10.40"/>
    </edge>
    <edge id=":n20_c0" function="crossing" crossingEdges="n20_n21 n21_n20">
        <lane id=":n20_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="226.40,8.40 213.60,8.40" outlineShape="226.50,10.40 213.50,10.40 213.49,9.18 213.16,8.18 212.60,7.40 211.82,6.84 211.49,6.73 213.60,6.40 226.40,6.40 228.51,6.73 228.18,6.84 227.40,7.40 226.84,8.18 226.51,9.18"/>
    </edge>
    <edge id=":n20_c1" function="crossing" crossingEdges="n20_n30 n30_n20">
        <lane id=":n20_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="228.40,-6.40 228.40,6.40" outlineShape="230.40,-6.40 230.40,6.50 226.40,10.40 228.40,10.40 230.40,8.40 230.40,6.40 226.40,10.40 226.40,-6.40"/>
    </edge>
    <edge id=":n20_c2" function="crossing" crossingEdges="n20_bs bs_n20">
        <lane id=":n20_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="211.60,6.40 211.60,-6.40" outlineShape="209.60,6.50 209.60,-6.50 213.60,-6.40 213.60,10.40 213.49,9.18 213.16,8.18 212.60,7.40 211.82,6.84 210.82,6.51"/>
    </edge>
    <edge id=":n20_w0" function="walkingarea">
        <lane id=":n20_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="209.60,6.40 209.60,8.40 211.60,10.40 213.60,10.40 213.49,9.18 213.16,8.18 212.60,7.40 211.82,6.84 210.82,6.51"/>
    </edge>
    <edge id=":n20_w1" function="walkingarea">
        <lane id=":n20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="226.40,10.40 228.40,10.40 230.40,8.40 230.40,6.40 229.18,6.51 228.18,6.84 227.40,7.40 226.84,8.18 226.51,9.18"/>
    </edge>
    <edge id=":n20_w2" function="walkingarea">
        <lane id=":n20_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="226.40,-6.40 230.40,-6.40 230.40,-8.40 209.60,-8.40 209.60,-6.40 213.60,-6.40"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="215.20,123.60 214.85,121.15 213.80,119.40 213.60,119.28"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="215.20,123.60 215.20,96.40"/>
        <lane id=":n21_1_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="218.40,123.60 218.40,96.40"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="218.40,123.60 219.11,117.34"/>
    </edge>
    <edge id=":n21_18" function="internal">
        <lane id=":n21_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="213.60,119.28 212.05,118.35 209.60,118.00"/>
    </edge>
    <edge id=":n21_19" function="internal">
        <lane id=":n21_19_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="219.11,117.34 219.15,116.95 221.40,112.20 225.15,109.35 230.40,108.40"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="230.40,118.00 227.95,118.35 226.20,119.40 226.08,119.60"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,118.00 209.60,118.00"/>
        <lane id=":n21_5_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,114.80 209.60,114.80"/>
        <lane id=":n21_5_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,111.60 209.60,111.60"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="230.40,111.60 226.45,110.89"/>
    </edge>
    <edge id=":n21_20" function="internal">
        <lane id=":n21_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="226.08,119.60 225.15,121.15 224.80,123.60"/>
    </edge>
    <edge id=":n21_21" function="internal">
        <lane id=":n21_21_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="226.45,110.89 225.15,110.65 221.40,107.80 219.15,103.05 218.40,96.40"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="224.80,96.40 225.15,98.85 226.20,100.60 226.40,100.72"/>
    </edge>
    <edge id=":n21_10" function="internal">
        <lane id=":n21_10_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="224.80,96.40 224.80,123.60"/>
        <lane id=":n21_10_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="221.60,96.40 221.60,123.60"/>
    </edge>
    <edge id=":n21_12" function="internal">
        <lane id=":n21_12_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="221.60,96.40 220.89,102.66"/>
    </edge>
    <edge id=":n21_22" function="internal">
        <lane id=":n21_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="226.40,100.72 227.95,101.65 230.40,102.00"/>
    </edge>
    <edge id=":n21_23" function="internal">
        <lane id=":n21_23_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="220.89,102.66 220.85,103.05 218.60,107.80 214.85,110.65 209.60,111.60"/>
    </edge>
    <edge id=":n21_13" function="internal">
        <lane id=":n21_13_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="209.60,102.00 212.05,101.65 213.80,100.60 213.92,100.40"/>
    </edge>
    <edge id=":n21_14" function="internal">
        <lane id=":n21_14_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,102.00 230.40,102.00"/>
        <lane id=":n21_14_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,105.20 230.40,105.20"/>
        <lane id=":n21_14_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,108.40 230.40,108.40"/>
    </edge>
    <edge id=":n21_17" function="internal">
        <lane id=":n21_17_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="209.60,108.40 213.55,109.11"/>
    </edge>
    <edge id=":n21_24" function="internal">
        <lane id=":n21_24_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="213.92,100.40 214.85,98.85 215.20,96.40"/>
    </edge>
    <edge id=":n21_25" function="internal">
        <lane id=":n21_25_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="213.55,109.11 214.85,109.35 218.60,112.20 220.85,116.95 221.60,123.60"/>
    </edge>
    <edge id=":n21_c0" function="crossing" crossingEdges="n21_n22 n22_n21">
        <lane id=":n21_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="226.40,121.60 213.60,121.60" outlineShape="226.50,123.60 213.50,123.60 209.60,119.60 209.60,121.60 211.60,123.60 213.60,123.60 209.60,119.60 230.40,119.60 229.18,119.71 228.18,120.04 227.40,120.60 226.84,121.38 226.51,122.38"/>
    </edge>
    <edge id=":n21_c1" function="crossing" crossingEdges="n21_n31 n31_n21">
        <lane id=":n21_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="228.40,100.40 228.40,119.60" outlineShape="230.40,100.30 230.40,119.70 226.40,123.60 228.40,123.60 230.40,121.60 230.40,119.60 226.40,123.60 226.40,96.40 226.51,97.62 226.84,98.62 227.40,99.40 228.18,99.96 229.18,100.29"/>
    </edge>
    <edge id=":n21_c2" function="crossing" crossingEdges="n21_n20 n20_n21">
        <lane id=":n21_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="213.60,98.40 226.40,98.40" outlineShape="213.50,96.40 226.50,96.40 230.40,100.40 230.40,98.40 228.40,96.40 226.40,96.40 230.40,100.40 209.60,100.40 210.82,100.29 211.82,99.96 212.60,99.40 213.16,98.62 213.49,97.62"/>
    </edge>
    <edge id=":n21_c3" function="crossing" crossingEdges="n21_n11 n11_n21">
        <lane id=":n21_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="211.60,119.60 211.60,100.40" outlineShape="209.60,119.70 209.60,100.30 213.60,96.40 211.60,96.40 209.60,98.40 209.60,100.40 213.60,96.40 213.60,123.60 213.49,122.38 213.16,121.38 212.60,120.60 211.82,120.04 210.82,119.71"/>
    </edge>
    <edge id=":n21_w0" function="walkingarea">
        <lane id=":n21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="209.60,119.60 209.60,121.60 211.60,123.60 213.60,123.60 213.49,122.38 213.16,121.38 212.60,120.60 211.82,120.04 210.82,119.71"/>
    </edge>
    <edge id=":n21_w1" function="walkingarea">
        <lane id=":n21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="226.40,123.60 228.40,123.60 230.40,121.60 230.40,119.60 229.18,119.71 228.18,120.04 227.40,120.60 226.84,121.38 226.51,122.38"/>
    </edge>
    <edge id=":n21_w2" function="walkingarea">
        <lane id=":n21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="230.40,100.40 230.40,98.40 228.40,96.40 226.40,96.40 226.51,97.62 226.84,98.62 227.40,99.40 228.18,99.96 229.18,100.29"/>
    </edge>
    <edge id=":n21_w3" function="walkingarea">
        <lane id=":n21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="213.60,96.40 211.60,96.40 209.60,98.40 209.60,100.40 210.82,100.29 211.82,99.96 212.60,99.40 213.16,98.62 213.49,97.62"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="215.20,233.60 214.85,231.15 213.80,229.40 213.60,229.28"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="215.20,233.60 215.20,206.40"/>
        <lane id=":n22_1_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="218.40,233.60 218.40,206.40"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="218.40,233.60 219.11,227.34"/>
    </edge>
    <edge id=":n22_18" function="internal">
        <lane id=":n22_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="213.60,229.28 212.05,228.35 209.60,228.00"/>
    </edge>
    <edge id=":n22_19" function="internal">
        <lane id=":n22_19_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="219.11,227.34 219.15,226.95 221.40,222.20 225.15,219.35 230.40,218.40"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="230.40,228.00 227.95,228.35 226.20,229.40 226.08,229.60"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,228.00 209.60,228.00"/>
        <lane id=":n22_5_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,224.80 209.60,224.80"/>
        <lane id=":n22_5_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,221.60 209.60,221.60"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="230.40,221.60 226.45,220.89"/>
    </edge>
    <edge id=":n22_20" function="internal">
        <lane id=":n22_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="226.08,229.60 225.15,231.15 224.80,233.60"/>
    </edge>
    <edge id=":n22_21" function="internal">
        <lane id=":n22_21_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="226.45,220.89 225.15,220.65 221.40,217.80 219.15,213.05 218.40,206.40"/>
    </edge>
    <edge id=":n22_9" function="internal">
        <lane id=":n22_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="224.80,206.40 225.15,208.85 226.20,210.60 226.40,210.72"/>
    </edge>
    <edge id=":n22_10" function="internal">
        <lane id=":n22_10_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="224.80,206.40 224.80,233.60"/>
        <lane id=":n22_10_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="221.60,206.40 221.60,233.60"/>
    </edge>
    <edge id=":n22_12" function="internal">
        <lane id=":n22_12_0" index="0" disallow="pedestrian" speed="9.84" length="6.30" width="3.20" shape="221.60,206.40 220.89,212.66"/>
    </edge>
    <edge id=":n22_22" function="internal">
        <lane id=":n22_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="226.40,210.72 227.95,211.65 230.40,212.00"/>
    </edge>
    <edge id=":n22_23" function="internal">
        <lane id=":n22_23_0" index="0" disallow="pedestrian" speed="9.84" length="15.70" width="3.20" shape="220.89,212.66 220.85,213.05 218.60,217.80 214.85,220.65 209.60,221.60"/>
    </edge>
    <edge id=":n22_13" function="internal">
        <lane id=":n22_13_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="209.60,212.00 212.05,211.65 213.80,210.60 213.92,210.40"/>
    </edge>
    <edge id=":n22_14" function="internal">
        <lane id=":n22_14_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,212.00 230.40,212.00"/>
        <lane id=":n22_14_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,215.20 230.40,215.20"/>
        <lane id=":n22_14_2" index="2" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,218.40 230.40,218.40"/>
    </edge>
    <edge id=":n22_17" function="internal">
        <lane id=":n22_17_0" index="0" disallow="pedestrian" speed="9.84" length="4.01" width="3.20" shape="209.60,218.40 213.55,219.11"/>
    </edge>
    <edge id=":n22_24" function="internal">
        <lane id=":n22_24_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="213.92,210.40 214.85,208.85 215.20,206.40"/>
    </edge>
    <edge id=":n22_25" function="internal">
        <lane id=":n22_25_0" index="0" disallow="pedestrian" speed="9.84" length="17.98" width="3.20" shape="213.55,219.11 214.85,219.35 218.60,222.20 220.85,226.95 221.60,233.60"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="n22_n23 n23_n22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="226.40,231.60 213.60,231.60" outlineShape="226.50,233.60 213.50,233.60 209.60,229.60 209.60,231.60 211.60,233.60 213.60,233.60 209.60,229.60 230.40,229.60 229.18,229.71 228.18,230.04 227.40,230.60 226.84,231.38 226.51,232.38"/>
    </edge>
    <edge id=":n22_c1" function="crossing" crossingEdges="n22_n32 n32_n22">
        <lane id=":n22_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="228.40,210.40 228.40,229.60" outlineShape="230.40,210.30 230.40,229.70 226.40,233.60 228.40,233.60 230.40,231.60 230.40,229.60 226.40,233.60 226.40,206.40 226.51,207.62 226.84,208.62 227.40,209.40 228.18,209.96 229.18,210.29"/>
    </edge>
    <edge id=":n22_c2" function="crossing" crossingEdges="n22_n21 n21_n22">
        <lane id=":n22_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="213.60,208.40 226.40,208.40" outlineShape="213.50,206.40 226.50,206.40 230.40,210.40 230.40,208.40 228.40,206.40 226.40,206.40 230.40,210.40 209.60,210.40 210.82,210.29 211.82,209.96 212.60,209.40 213.16,208.62 213.49,207.62"/>
    </edge>
    <edge id=":n22_c3" function="crossing" crossingEdges="n22_bn bn_n22">
        <lane id=":n22_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="211.60,229.60 211.60,210.40" outlineShape="209.60,229.70 209.60,210.30 213.60,206.40 211.60,206.40 209.60,208.40 209.60,210.40 213.60,206.40 213.60,233.60 213.49,232.38 213.16,231.38 212.60,230.60 211.82,230.04 210.82,229.71"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="209.60,229.60 209.60,231.60 211.60,233.60 213.60,233.60 213.49,232.38 213.16,231.38 212.60,230.60 211.82,230.04 210.82,229.71"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="226.40,233.60 228.40,233.60 230.40,231.60 230.40,229.60 229.18,229.71 228.18,230.04 227.40,230.60 226.84,231.38 226.51,232.38"/>
    </edge>
    <edge id=":n22_w2" function="walkingarea">
        <lane id=":n22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="230.40,210.40 230.40,208.40 228.40,206.40 226.40,206.40 226.51,207.62 226.84,208.62 227.40,209.40 228.18,209.96 229.18,210.29"/>
    </edge>
    <edge id=":n22_w3" function="walkingarea">
        <lane id=":n22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="213.60,206.40 211.60,206.40 209.60,208.40 209.60,210.40 210.82,210.29 211.82,209.96 212.60,209.40 213.16,208.62 213.49,207.62"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,334.80 209.60,334.80"/>
        <lane id=":n23_0_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="230.40,331.60 209.60,331.60"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="230.40,331.60 225.44,330.89"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="225.44,330.89 225.15,330.85 221.40,328.60 219.15,324.85 218.40,319.60"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="224.80,319.60 225.15,322.05 226.20,323.80 227.95,324.85 230.40,325.20"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="221.60,319.60 220.85,324.85 218.60,328.60 214.85,330.85 209.60,331.60"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="209.60,325.20 212.05,324.85 213.80,323.80 213.92,323.60"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,325.20 230.40,325.20"/>
        <lane id=":n23_6_1" index="1" disallow="pedestrian" speed="11.11" length="20.80" width="3.20" shape="209.60,328.40 230.40,328.40"/>
    </edge>
    <edge id=":n23_9" function="internal">
        <lane id=":n23_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="213.92,323.60 214.85,322.05 215.20,319.60"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="n23_n33 n33_n23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="228.40,323.60 228.40,336.40" outlineShape="230.40,323.60 230.40,336.40 226.40,336.40 226.40,319.60 226.51,320.82 226.84,321.82 227.40,322.60 228.18,323.16 229.18,323.49"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="n23_n22 n22_n23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="213.60,321.60 226.40,321.60" outlineShape="213.50,319.60 226.50,319.60 230.40,323.60 230.40,321.60 228.40,319.60 226.40,319.60 230.40,323.60 209.60,323.60 210.82,323.49 211.82,323.16 212.60,322.60 213.16,321.82 213.49,320.82"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="n23_n13 n13_n23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="211.60,336.40 211.60,323.60" outlineShape="209.60,336.40 209.60,323.60 213.60,319.60 211.60,319.60 209.60,321.60 209.60,323.60 213.60,319.60 213.60,336.40"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="213.60,336.40 209.60,336.40 209.60,338.40 230.40,338.40 230.40,336.40 226.40,336.40"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="230.40,323.60 230.40,321.60 228.40,319.60 226.40,319.60 226.51,320.82 226.84,321.82 227.40,322.60 228.18,323.16 229.18,323.49"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="213.60,319.60 211.60,319.60 209.60,321.60 209.60,323.60 210.82,323.49 211.82,323.16 212.60,322.60 213.16,321.82 213.49,320.82"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="325.20,8.40 324.98,6.82 324.30,5.70 323.17,5.02 321.60,4.80"/>
        <lane id=":n30_0_1" index="1" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="328.40,8.40 327.98,5.42 326.70,3.30 324.57,2.02 321.60,1.60"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="321.60,-4.80 327.38,-3.98 331.50,-1.50 333.98,2.62 334.80,8.40"/>
        <lane id=":n30_2_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="321.60,-1.60 325.98,-0.98 329.10,0.90 330.98,4.02 331.60,8.40"/>
    </edge>
    <edge id=":n30_c0" function="crossing" crossingEdges="n30_n31 n31_n30">
        <lane id=":n30_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="336.40,6.40 323.60,6.40" outlineShape="336.40,8.40 323.60,8.40 321.60,6.40 321.60,8.40 323.60,8.40 323.60,4.40 336.40,4.40 338.04,4.40 337.93,3.27 336.53,-0.93 334.20,-4.20 330.93,-6.53 326.73,-7.93 321.60,-8.40 321.60,-6.40 326.12,-5.99 329.82,-4.76 332.70,-2.70 334.76,0.18 335.99,3.88"/>
    </edge>
    <edge id=":n30_w0" function="walkingarea">
        <lane id=":n30_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="321.60,6.40 321.60,8.40 323.60,8.40 323.54,7.79 323.38,7.29 323.10,6.90 322.71,6.62 322.21,6.46"/>
    </edge>
    <edge id=":n30_w1" function="walkingarea">
        <lane id=":n30_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="336.40,8.40 338.40,8.40 337.93,3.27 336.53,-0.93 334.20,-4.20 330.93,-6.53 326.73,-7.93 321.60,-8.40 321.60,-6.40 326.12,-5.99 329.82,-4.76 332.70,-2.70 334.76,0.18 335.99,3.88"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="325.20,123.60 324.85,121.15 323.80,119.40 322.05,118.35 319.60,118.00"/>
        <lane id=":n31_0_1" index="1" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="328.40,123.60 327.85,119.75 326.20,117.00 323.45,115.35 319.60,114.80"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="328.40,123.60 327.90,115.50 326.80,110.00 325.70,104.50 325.20,96.40"/>
        <lane id=":n31_2_1" index="1" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="328.40,123.60 328.40,96.40"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="334.80,96.40 334.80,123.60"/>
        <lane id=":n31_4_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="331.60,96.40 331.60,123.60"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" disallow="pedestrian" speed="10.41" length="24.73" width="3.20" shape="331.60,96.40 330.85,104.45 328.60,110.20 324.85,113.65 319.60,114.80"/>
        <lane id=":n31_6_1" index="1" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="331.60,96.40 330.85,103.05 328.60,107.80 324.85,110.65 319.60,111.60"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="319.60,102.00 322.05,101.65 323.80,100.60 323.92,100.40"/>
        <lane id=":n31_8_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="319.60,105.20 323.45,104.65 326.20,103.00 327.76,100.40"/>
    </edge>
    <edge id=":n31_10" function="internal">
        <lane id=":n31_10_0" index="0" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="319.60,108.40 324.85,109.35 328.60,112.20 330.85,116.95 331.60,123.60"/>
    </edge>
    <edge id=":n31_11" function="internal">
        <lane id=":n31_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="323.92,100.40 324.85,98.85 325.20,96.40"/>
        <lane id=":n31_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="327.76,100.40 327.85,100.25 328.40,96.40"/>
    </edge>
    <edge id=":n31_c0" function="crossing" crossingEdges="n31_n32 n32_n31">
        <lane id=":n31_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="336.40,121.60 323.60,121.60" outlineShape="336.40,123.60 323.60,123.60 319.60,119.60 319.60,121.60 321.60,123.60 323.60,123.60 319.60,119.60 336.40,119.60"/>
    </edge>
    <edge id=":n31_c1" function="crossing" crossingEdges="n31_n30 n30_n31">
        <lane id=":n31_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="323.60,98.40 336.40,98.40" outlineShape="323.60,96.40 336.40,96.40 336.40,100.40 319.60,100.40 320.82,100.29 321.82,99.96 322.60,99.40 323.16,98.62 323.49,97.62"/>
    </edge>
    <edge id=":n31_c2" function="crossing" crossingEdges="n31_n21 n21_n31">
        <lane id=":n31_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="321.60,119.60 321.60,100.40" outlineShape="319.60,119.70 319.60,100.30 323.60,96.40 321.60,96.40 319.60,98.40 319.60,100.40 323.60,96.40 323.60,123.60 323.49,122.38 323.16,121.38 322.60,120.60 321.82,120.04 320.82,119.71"/>
    </edge>
    <edge id=":n31_w0" function="walkingarea">
        <lane id=":n31_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="319.60,119.60 319.60,121.60 321.60,123.60 323.60,123.60 323.49,122.38 323.16,121.38 322.60,120.60 321.82,120.04 320.82,119.71"/>
    </edge>
    <edge id=":n31_w1" function="walkingarea">
        <lane id=":n31_w1_0" index="0" allow="pedestrian" speed="2.78" length="17.55" width="4.00" shape="336.40,119.60 336.40,123.60 338.40,123.60 338.40,96.40 336.40,96.40 336.40,100.40"/>
    </edge>
    <edge id=":n31_w2" function="walkingarea">
        <lane id=":n31_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="323.60,96.40 321.60,96.40 319.60,98.40 319.60,100.40 320.82,100.29 321.82,99.96 322.60,99.40 323.16,98.62 323.49,97.62"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="325.20,233.60 324.85,231.15 323.80,229.40 322.05,228.35 319.60,228.00"/>
        <lane id=":n32_0_1" index="1" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="328.40,233.60 327.85,229.75 326.20,227.00 323.45,225.35 319.60,224.80"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="328.40,233.60 327.90,225.50 326.80,220.00 325.70,214.50 325.20,206.40"/>
        <lane id=":n32_2_1" index="1" disallow="pedestrian" speed="11.11" length="27.32" width="3.20" shape="328.40,233.60 328.40,206.40"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="334.80,206.40 334.80,233.60"/>
        <lane id=":n32_4_1" index="1" disallow="pedestrian" speed="11.11" length="27.20" width="3.20" shape="331.60,206.40 331.60,233.60"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" disallow="pedestrian" speed="10.41" length="24.73" width="3.20" shape="331.60,206.40 330.85,214.45 328.60,220.20 324.85,223.65 319.60,224.80"/>
        <lane id=":n32_6_1" index="1" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="331.60,206.40 330.85,213.05 328.60,217.80 324.85,220.65 319.60,221.60"/>
    </edge>
    <edge id=":n32_8" function="internal">
        <lane id=":n32_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="319.60,212.00 322.05,211.65 323.80,210.60 323.92,210.40"/>
        <lane id=":n32_8_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="319.60,215.20 323.45,214.65 326.20,213.00 327.76,210.40"/>
    </edge>
    <edge id=":n32_10" function="internal">
        <lane id=":n32_10_0" index="0" disallow="pedestrian" speed="9.84" length="21.99" width="3.20" shape="319.60,218.40 324.85,219.35 328.60,222.20 330.85,226.95 331.60,233.60"/>
    </edge>
    <edge id=":n32_11" function="internal">
        <lane id=":n32_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="323.92,210.40 324.85,208.85 325.20,206.40"/>
        <lane id=":n32_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="327.76,210.40 327.85,210.25 328.40,206.40"/>
    </edge>
    <edge id=":n32_c0" function="crossing" crossingEdges="n32_n33 n33_n32">
        <lane id=":n32_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="336.40,231.60 323.60,231.60" outlineShape="336.40,233.60 323.60,233.60 319.60,229.60 319.60,231.60 321.60,233.60 323.60,233.60 319.60,229.60 336.40,229.60"/>
    </edge>
    <edge id=":n32_c1" function="crossing" crossingEdges="n32_n31 n31_n32">
        <lane id=":n32_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="323.60,208.40 336.40,208.40" outlineShape="323.60,206.40 336.40,206.40 336.40,210.40 319.60,210.40 320.82,210.29 321.82,209.96 322.60,209.40 323.16,208.62 323.49,207.62"/>
    </edge>
    <edge id=":n32_c2" function="crossing" crossingEdges="n32_n22 n22_n32">
        <lane id=":n32_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="321.60,229.60 321.60,210.40" outlineShape="319.60,229.70 319.60,210.30 323.60,206.40 321.60,206.40 319.60,208.40 319.60,210.40 323.60,206.40 323.60,233.60 323.49,232.38 323.16,231.38 322.60,230.60 321.82,230.04 320.82,229.71"/>
    </edge>
    <edge id=":n32_w0" function="walkingarea">
        <lane id=":n32_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="319.60,229.60 319.60,231.60 321.60,233.60 323.60,233.60 323.49,232.38 323.16,231.38 322.60,230.60 321.82,230.04 320.82,229.71"/>
    </edge>
    <edge id=":n32_w1" function="walkingarea">
        <lane id=":n32_w1_0" index="0" allow="pedestrian" speed="2.78" length="17.55" width="4.00" shape="336.40,229.60 336.40,233.60 338.40,233.60 338.40,206.40 336.40,206.40 336.40,210.40"/>
    </edge>
    <edge id=":n32_w2" function="walkingarea">
        <lane id=":n32_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="323.60,206.40 321.60,206.40 319.60,208.40 319.60,210.40 320.82,210.29 321.82,209.96 322.60,209.40 323.16,208.62 323.49,207.62"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="334.80,321.60 333.98,327.38 331.50,331.50 327.38,333.98 321.60,334.80"/>
        <lane id=":n33_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="331.60,321.60 330.98,325.98 329.10,329.10 325.98,330.98 321.60,331.60"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="321.60,325.20 323.18,324.98 324.30,324.30 324.97,323.17 325.20,321.60"/>
        <lane id=":n33_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" width="3.20" shape="321.60,328.40 324.57,327.98 326.70,326.70 327.36,325.60"/>
    </edge>
    <edge id=":n33_4" function="internal">
        <lane id=":n33_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" width="3.20" shape="327.36,325.60 327.98,324.57 328.40,321.60"/>
    </edge>
    <edge id=":n33_c0" function="crossing" crossingEdges="n33_n32 n32_n33">
        <lane id=":n33_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="323.60,323.60 336.40,323.60" outlineShape="323.60,321.60 336.40,321.60 338.04,325.60 338.40,321.60 336.40,321.60 336.40,325.60 323.60,325.60 321.60,323.60 322.21,323.54 322.71,323.38 323.10,323.10 323.38,322.71 323.54,322.21"/>
    </edge>
    <edge id=":n33_w0" function="walkingarea">
        <lane id=":n33_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="321.60,336.40 321.60,338.40 326.73,337.93 330.93,336.53 334.20,334.20 336.53,330.93 337.93,326.73 338.40,321.60 336.40,321.60 335.99,326.12 334.76,329.82 332.70,332.70 329.82,334.76 326.12,335.99"/>
    </edge>
    <edge id=":n33_w1" function="walkingarea">
        <lane id=":n33_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="323.60,321.60 321.60,321.60 321.60,323.60 322.21,323.54 322.71,323.38 323.10,323.10 323.38,322.71 323.54,322.21"/>
    </edge>

    <edge id="bn_bs" from="bn" to="bs" priority="1" shape="165.00,220.00 165.00,180.00,3.31 165.00,166.40,5.02 165.00,140.00,7.00 165.00,80.00,7.00 165.00,50.40,4.78 165.00,40.00,3.54 165.00,0.00">
        <lane id="bn_bs_0" index="0" disallow="pedestrian" speed="8.33" length="196.76" width="3.20" shape="163.40,206.40 163.40,180.00,3.31 163.40,166.40,5.02 163.40,140.00,7.00 163.40,80.00,7.00 163.40,50.40,4.78 163.40,40.00,3.54 163.40,10.40"/>
    </edge>
    <edge id="bn_n12" from="bn" to="n12" priority="3">
        <lane id="bn_n12_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="159.80,230.60 120.40,230.60"/>
        <lane id="bn_n12_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="159.80,228.00 120.40,228.00"/>
        <lane id="bn_n12_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="159.80,224.80 120.40,224.80"/>
        <lane id="bn_n12_3" index="3" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="159.80,221.60 120.40,221.60"/>
    </edge>
    <edge id="bn_n22" from="bn" to="n22" priority="3">
        <lane id="bn_n22_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="170.20,209.40 209.60,209.40"/>
        <lane id="bn_n22_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="170.20,212.00 209.60,212.00"/>
        <lane id="bn_n22_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="170.20,215.20 209.60,215.20"/>
        <lane id="bn_n22_3" index="3" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="170.20,218.40 209.60,218.40"/>
    </edge>
    <edge id="bs_bn" from="bs" to="bn" priority="1" shape="165.00,0.00 165.00,40.00,3.54 165.00,50.40,4.78 165.00,80.00,7.00 165.00,140.00,7.00 165.00,166.40,5.02 165.00,180.00,3.31 165.00,220.00">
        <lane id="bs_bn_0" index="0" disallow="pedestrian" speed="8.33" length="196.76" width="3.20" shape="166.60,10.40 166.60,40.00,3.54 166.60,50.40,4.78 166.60,80.00,7.00 166.60,140.00,7.00 166.60,166.40,5.02 166.60,180.00,3.31 166.60,206.40"/>
    </edge>
    <edge id="bs_n10" from="bs" to="n10" priority="3">
        <lane id="bs_n10_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="159.80,7.40 120.40,7.40"/>
        <lane id="bs_n10_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="159.80,4.80 120.40,4.80"/>
        <lane id="bs_n10_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="159.80,1.60 120.40,1.60"/>
    </edge>
    <edge id="bs_n20" from="bs" to="n20" priority="3">
        <lane id="bs_n20_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="170.20,-7.40 209.60,-7.40"/>
        <lane id="bs_n20_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="170.20,-4.80 209.60,-4.80"/>
        <lane id="bs_n20_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="170.20,-1.60 209.60,-1.60"/>
    </edge>
    <edge id="n00_n01" from="n00" to="n01" priority="2">
        <lane id="n00_n01_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="7.40,8.40 7.40,96.40"/>
        <lane id="n00_n01_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="4.80,8.40 4.80,96.40"/>
        <lane id="n00_n01_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="1.60,8.40 1.60,96.40"/>
    </edge>
    <edge id="n00_n10" from="n00" to="n10" priority="3">
        <lane id="n00_n10_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="8.40,-7.40 99.60,-7.40"/>
        <lane id="n00_n10_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="8.40,-4.80 99.60,-4.80"/>
        <lane id="n00_n10_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="8.40,-1.60 99.60,-1.60"/>
    </edge>
    <edge id="n01_n00" from="n01" to="n00" priority="2">
        <lane id="n01_n00_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="-7.40,96.40 -7.40,8.40"/>
        <lane id="n01_n00_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="-4.80,96.40 -4.80,8.40"/>
        <lane id="n01_n00_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="-1.60,96.40 -1.60,8.40"/>
    </edge>
    <edge id="n01_n02" from="n01" to="n02" priority="2">
        <lane id="n01_n02_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="7.40,123.60 7.40,206.40"/>
        <lane id="n01_n02_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="4.80,123.60 4.80,206.40"/>
        <lane id="n01_n02_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="1.60,123.60 1.60,206.40"/>
    </edge>
    <edge id="n01_n11" from="n01" to="n11" priority="3">
        <lane id="n01_n11_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="10.40,99.40 99.60,99.40"/>
        <lane id="n01_n11_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="10.40,102.00 99.60,102.00"/>
        <lane id="n01_n11_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="10.40,105.20 99.60,105.20"/>
        <lane id="n01_n11_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="10.40,108.40 99.60,108.40"/>
    </edge>
    <edge id="n02_n01" from="n02" to="n01" priority="2">
        <lane id="n02_n01_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="-7.40,206.40 -7.40,123.60"/>
        <lane id="n02_n01_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="-4.80,206.40 -4.80,123.60"/>
        <lane id="n02_n01_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="-1.60,206.40 -1.60,123.60"/>
    </edge>
    <edge id="n02_n03" from="n02" to="n03" priority="2">
        <lane id="n02_n03_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="7.40,233.60 7.40,321.60"/>
        <lane id="n02_n03_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="4.80,233.60 4.80,321.60"/>
        <lane id="n02_n03_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="1.60,233.60 1.60,321.60"/>
    </edge>
    <edge id="n02_n12" from="n02" to="n12" priority="3">
        <lane id="n02_n12_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="10.40,209.40 99.60,209.40"/>
        <lane id="n02_n12_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="10.40,212.00 99.60,212.00"/>
        <lane id="n02_n12_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="10.40,215.20 99.60,215.20"/>
        <lane id="n02_n12_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="10.40,218.40 99.60,218.40"/>
    </edge>
    <edge id="n03_n02" from="n03" to="n02" priority="2">
        <lane id="n03_n02_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="-7.40,321.60 -7.40,233.60"/>
        <lane id="n03_n02_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="-4.80,321.60 -4.80,233.60"/>
        <lane id="n03_n02_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="-1.60,321.60 -1.60,233.60"/>
    </edge>
    <edge id="n03_n13" from="n03" to="n13" priority="3">
        <lane id="n03_n13_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="8.40,322.60 99.60,322.60"/>
        <lane id="n03_n13_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="8.40,325.20 99.60,325.20"/>
        <lane id="n03_n13_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="8.40,328.40 99.60,328.40"/>
    </edge>
    <edge id="n10_bs" from="n10" to="bs" priority="3">
        <lane id="n10_bs_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="120.40,-7.40 159.80,-7.40"/>
        <lane id="n10_bs_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="120.40,-4.80 159.80,-4.80"/>
        <lane id="n10_bs_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="120.40,-1.60 159.80,-1.60"/>
    </edge>
    <edge id="n10_n00" from="n10" to="n00" priority="3">
        <lane id="n10_n00_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="99.60,7.40 8.40,7.40"/>
        <lane id="n10_n00_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="99.60,4.80 8.40,4.80"/>
        <lane id="n10_n00_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="99.60,1.60 8.40,1.60"/>
    </edge>
    <edge id="n10_n11" from="n10" to="n11" priority="2">
        <lane id="n10_n11_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="117.40,10.40 117.40,96.40"/>
        <lane id="n10_n11_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="114.80,10.40 114.80,96.40"/>
        <lane id="n10_n11_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="111.60,10.40 111.60,96.40"/>
    </edge>
    <edge id="n11_n01" from="n11" to="n01" priority="3">
        <lane id="n11_n01_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="99.60,120.60 10.40,120.60"/>
        <lane id="n11_n01_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="99.60,118.00 10.40,118.00"/>
        <lane id="n11_n01_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="99.60,114.80 10.40,114.80"/>
        <lane id="n11_n01_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="99.60,111.60 10.40,111.60"/>
    </edge>
    <edge id="n11_n10" from="n11" to="n10" priority="2">
        <lane id="n11_n10_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="102.60,96.40 102.60,10.40"/>
        <lane id="n11_n10_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="105.20,96.40 105.20,10.40"/>
        <lane id="n11_n10_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="108.40,96.40 108.40,10.40"/>
    </edge>
    <edge id="n11_n12" from="n11" to="n12" priority="2">
        <lane id="n11_n12_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="117.40,123.60 117.40,206.40"/>
        <lane id="n11_n12_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="114.80,123.60 114.80,206.40"/>
        <lane id="n11_n12_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="111.60,123.60 111.60,206.40"/>
    </edge>
    <edge id="n11_n21" from="n11" to="n21" priority="3">
        <lane id="n11_n21_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="120.40,99.40 209.60,99.40"/>
        <lane id="n11_n21_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="120.40,102.00 209.60,102.00"/>
        <lane id="n11_n21_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="120.40,105.20 209.60,105.20"/>
        <lane id="n11_n21_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="120.40,108.40 209.60,108.40"/>
    </edge>
    <edge id="n12_bn" from="n12" to="bn" priority="3">
        <lane id="n12_bn_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="120.40,209.40 159.80,209.40"/>
        <lane id="n12_bn_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="120.40,212.00 159.80,212.00"/>
        <lane id="n12_bn_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="120.40,215.20 159.80,215.20"/>
        <lane id="n12_bn_3" index="3" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="120.40,218.40 159.80,218.40"/>
    </edge>
    <edge id="n12_n02" from="n12" to="n02" priority="3">
        <lane id="n12_n02_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="99.60,230.60 10.40,230.60"/>
        <lane id="n12_n02_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="99.60,228.00 10.40,228.00"/>
        <lane id="n12_n02_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="99.60,224.80 10.40,224.80"/>
        <lane id="n12_n02_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="99.60,221.60 10.40,221.60"/>
    </edge>
    <edge id="n12_n11" from="n12" to="n11" priority="2">
        <lane id="n12_n11_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="102.60,206.40 102.60,123.60"/>
        <lane id="n12_n11_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="105.20,206.40 105.20,123.60"/>
        <lane id="n12_n11_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="108.40,206.40 108.40,123.60"/>
    </edge>
    <edge id="n12_n13" from="n12" to="n13" priority="2">
        <lane id="n12_n13_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="117.40,233.60 117.40,319.60"/>
        <lane id="n12_n13_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="114.80,233.60 114.80,319.60"/>
        <lane id="n12_n13_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="111.60,233.60 111.60,319.60"/>
    </edge>
    <edge id="n13_n03" from="n13" to="n03" priority="3">
        <lane id="n13_n03_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="99.60,337.40 8.40,337.40"/>
        <lane id="n13_n03_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="99.60,334.80 8.40,334.80"/>
        <lane id="n13_n03_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="99.60,331.60 8.40,331.60"/>
    </edge>
    <edge id="n13_n12" from="n13" to="n12" priority="2">
        <lane id="n13_n12_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="102.60,319.60 102.60,233.60"/>
        <lane id="n13_n12_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="105.20,319.60 105.20,233.60"/>
        <lane id="n13_n12_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="108.40,319.60 108.40,233.60"/>
    </edge>
    <edge id="n13_n23" from="n13" to="n23" priority="3">
        <lane id="n13_n23_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="120.40,322.60 209.60,322.60"/>
        <lane id="n13_n23_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="120.40,325.20 209.60,325.20"/>
        <lane id="n13_n23_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="120.40,328.40 209.60,328.40"/>
    </edge>
    <edge id="n20_bs" from="n20" to="bs" priority="3">
        <lane id="n20_bs_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="209.60,7.40 170.20,7.40"/>
        <lane id="n20_bs_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="209.60,4.80 170.20,4.80"/>
        <lane id="n20_bs_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="209.60,1.60 170.20,1.60"/>
    </edge>
    <edge id="n20_n21" from="n20" to="n21" priority="2">
        <lane id="n20_n21_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="227.40,10.40 227.40,96.40"/>
        <lane id="n20_n21_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="224.80,10.40 224.80,96.40"/>
        <lane id="n20_n21_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="221.60,10.40 221.60,96.40"/>
    </edge>
    <edge id="n20_n30" from="n20" to="n30" priority="3">
        <lane id="n20_n30_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="230.40,-7.40 321.60,-7.40"/>
        <lane id="n20_n30_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="230.40,-4.80 321.60,-4.80"/>
        <lane id="n20_n30_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="230.40,-1.60 321.60,-1.60"/>
    </edge>
    <edge id="n21_n11" from="n21" to="n11" priority="3">
        <lane id="n21_n11_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="209.60,120.60 120.40,120.60"/>
        <lane id="n21_n11_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="209.60,118.00 120.40,118.00"/>
        <lane id="n21_n11_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="209.60,114.80 120.40,114.80"/>
        <lane id="n21_n11_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="209.60,111.60 120.40,111.60"/>
    </edge>
    <edge id="n21_n20" from="n21" to="n20" priority="2">
        <lane id="n21_n20_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="212.60,96.40 212.60,10.40"/>
        <lane id="n21_n20_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="215.20,96.40 215.20,10.40"/>
        <lane id="n21_n20_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="218.40,96.40 218.40,10.40"/>
    </edge>
    <edge id="n21_n22" from="n21" to="n22" priority="2">
        <lane id="n21_n22_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="227.40,123.60 227.40,206.40"/>
        <lane id="n21_n22_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="224.80,123.60 224.80,206.40"/>
        <lane id="n21_n22_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="221.60,123.60 221.60,206.40"/>
    </edge>
    <edge id="n21_n31" from="n21" to="n31" priority="3">
        <lane id="n21_n31_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="230.40,99.40 319.60,99.40"/>
        <lane id="n21_n31_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="230.40,102.00 319.60,102.00"/>
        <lane id="n21_n31_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="230.40,105.20 319.60,105.20"/>
        <lane id="n21_n31_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="230.40,108.40 319.60,108.40"/>
    </edge>
    <edge id="n22_bn" from="n22" to="bn" priority="3">
        <lane id="n22_bn_0" index="0" allow="pedestrian" speed="11.11" length="39.40" width="2.00" shape="209.60,230.60 170.20,230.60"/>
        <lane id="n22_bn_1" index="1" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="209.60,228.00 170.20,228.00"/>
        <lane id="n22_bn_2" index="2" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="209.60,224.80 170.20,224.80"/>
        <lane id="n22_bn_3" index="3" disallow="pedestrian" speed="11.11" length="39.40" width="3.20" shape="209.60,221.60 170.20,221.60"/>
    </edge>
    <edge id="n22_n21" from="n22" to="n21" priority="2">
        <lane id="n22_n21_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="212.60,206.40 212.60,123.60"/>
        <lane id="n22_n21_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="215.20,206.40 215.20,123.60"/>
        <lane id="n22_n21_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="218.40,206.40 218.40,123.60"/>
    </edge>
    <edge id="n22_n23" from="n22" to="n23" priority="2">
        <lane id="n22_n23_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="227.40,233.60 227.40,319.60"/>
        <lane id="n22_n23_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="224.80,233.60 224.80,319.60"/>
        <lane id="n22_n23_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="221.60,233.60 221.60,319.60"/>
    </edge>
    <edge id="n22_n32" from="n22" to="n32" priority="3">
        <lane id="n22_n32_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="230.40,209.40 319.60,209.40"/>
        <lane id="n22_n32_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="230.40,212.00 319.60,212.00"/>
        <lane id="n22_n32_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="230.40,215.20 319.60,215.20"/>
        <lane id="n22_n32_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="230.40,218.40 319.60,218.40"/>
    </edge>
    <edge id="n23_n13" from="n23" to="n13" priority="3">
        <lane id="n23_n13_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="209.60,337.40 120.40,337.40"/>
        <lane id="n23_n13_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="209.60,334.80 120.40,334.80"/>
        <lane id="n23_n13_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="209.60,331.60 120.40,331.60"/>
    </edge>
    <edge id="n23_n22" from="n23" to="n22" priority="2">
        <lane id="n23_n22_0" index="0" allow="pedestrian" speed="11.11" length="86.00" width="2.00" shape="212.60,319.60 212.60,233.60"/>
        <lane id="n23_n22_1" index="1" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="215.20,319.60 215.20,233.60"/>
        <lane id="n23_n22_2" index="2" disallow="pedestrian" speed="11.11" length="86.00" width="3.20" shape="218.40,319.60 218.40,233.60"/>
    </edge>
    <edge id="n23_n33" from="n23" to="n33" priority="3">
        <lane id="n23_n33_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="230.40,322.60 321.60,322.60"/>
        <lane id="n23_n33_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="230.40,325.20 321.60,325.20"/>
        <lane id="n23_n33_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="230.40,328.40 321.60,328.40"/>
    </edge>
    <edge id="n30_n20" from="n30" to="n20" priority="3">
        <lane id="n30_n20_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="321.60,7.40 230.40,7.40"/>
        <lane id="n30_n20_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="321.60,4.80 230.40,4.80"/>
        <lane id="n30_n20_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="321.60,1.60 230.40,1.60"/>
    </edge>
    <edge id="n30_n31" from="n30" to="n31" priority="2">
        <lane id="n30_n31_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="337.40,8.40 337.40,96.40"/>
        <lane id="n30_n31_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="334.80,8.40 334.80,96.40"/>
        <lane id="n30_n31_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="331.60,8.40 331.60,96.40"/>
    </edge>
    <edge id="n31_n21" from="n31" to="n21" priority="3">
        <lane id="n31_n21_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="319.60,120.60 230.40,120.60"/>
        <lane id="n31_n21_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="319.60,118.00 230.40,118.00"/>
        <lane id="n31_n21_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="319.60,114.80 230.40,114.80"/>
        <lane id="n31_n21_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="319.60,111.60 230.40,111.60"/>
    </edge>
    <edge id="n31_n30" from="n31" to="n30" priority="2">
        <lane id="n31_n30_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="322.60,96.40 322.60,8.40"/>
        <lane id="n31_n30_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="325.20,96.40 325.20,8.40"/>
        <lane id="n31_n30_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="328.40,96.40 328.40,8.40"/>
    </edge>
    <edge id="n31_n32" from="n31" to="n32" priority="2">
        <lane id="n31_n32_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="337.40,123.60 337.40,206.40"/>
        <lane id="n31_n32_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="334.80,123.60 334.80,206.40"/>
        <lane id="n31_n32_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="331.60,123.60 331.60,206.40"/>
    </edge>
    <edge id="n32_n22" from="n32" to="n22" priority="3">
        <lane id="n32_n22_0" index="0" allow="pedestrian" speed="11.11" length="89.20" width="2.00" shape="319.60,230.60 230.40,230.60"/>
        <lane id="n32_n22_1" index="1" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="319.60,228.00 230.40,228.00"/>
        <lane id="n32_n22_2" index="2" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="319.60,224.80 230.40,224.80"/>
        <lane id="n32_n22_3" index="3" disallow="pedestrian" speed="11.11" length="89.20" width="3.20" shape="319.60,221.60 230.40,221.60"/>
    </edge>
    <edge id="n32_n31" from="n32" to="n31" priority="2">
        <lane id="n32_n31_0" index="0" allow="pedestrian" speed="11.11" length="82.80" width="2.00" shape="322.60,206.40 322.60,123.60"/>
        <lane id="n32_n31_1" index="1" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="325.20,206.40 325.20,123.60"/>
        <lane id="n32_n31_2" index="2" disallow="pedestrian" speed="11.11" length="82.80" width="3.20" shape="328.40,206.40 328.40,123.60"/>
    </edge>
    <edge id="n32_n33" from="n32" to="n33" priority="2">
        <lane id="n32_n33_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="337.40,233.60 337.40,321.60"/>
        <lane id="n32_n33_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="334.80,233.60 334.80,321.60"/>
        <lane id="n32_n33_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="331.60,233.60 331.60,321.60"/>
    </edge>
    <edge id="n33_n23" from="n33" to="n23" priority="3">
        <lane id="n33_n23_0" index="0" allow="pedestrian" speed="11.11" length="91.20" width="2.00" shape="321.60,337.40 230.40,337.40"/>
        <lane id="n33_n23_1" index="1" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="321.60,334.80 230.40,334.80"/>
        <lane id="n33_n23_2" index="2" disallow="pedestrian" speed="11.11" length="91.20" width="3.20" shape="321.60,331.60 230.40,331.60"/>
    </edge>
    <edge id="n33_n32" from="n33" to="n32" priority="2">
        <lane id="n33_n32_0" index="0" allow="pedestrian" speed="11.11" length="88.00" width="2.00" shape="322.60,321.60 322.60,233.60"/>
        <lane id="n33_n32_1" index="1" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="325.20,321.60 325.20,233.60"/>
        <lane id="n33_n32_2" index="2" disallow="pedestrian" speed="11.11" length="88.00" width="3.20" shape="328.40,321.60 328.40,233.60"/>
    </edge>

    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n12" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>

    <junction id="bn" type="priority" x="165.00" y="220.00" incLanes="n22_bn_0 n22_bn_1 n22_bn_2 n22_bn_3 bs_bn_0 n12_bn_0 n12_bn_1 n12_bn_2 n12_bn_3 :bn_w1_0 :bn_w2_0 :bn_w0_0" intLanes=":bn_0_0 :bn_0_1 :bn_0_2 :bn_11_0 :bn_4_0 :bn_5_0 :bn_5_1 :bn_12_0 :bn_8_0 :bn_8_1 :bn_8_2 :bn_c0_0 :bn_c1_0 :bn_c2_0" shape="170.20,231.60 170.20,208.40 169.09,208.18 168.70,207.90 168.42,207.51 168.26,207.01 168.20,206.40 161.80,206.40 161.58,207.51 161.30,207.90 160.91,208.18 160.41,208.34 159.80,208.40 159.80,231.60">
        <request index="0"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="3"  response="01011110000000" foes="01111111100000" cont="1"/>
        <request index="4"  response="00111100000000" foes="01111100000000" cont="0"/>
        <request index="5"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="6"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001000" cont="1"/>
        <request index="8"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="10" response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="11" response="00011100001111" foes="00011100011111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000011111000" cont="0"/>
        <request index="13" response="00011110000111" foes="00011111100111" cont="0"/>
    </junction>
    <junction id="bs" type="priority" x="165.00" y="0.00" incLanes="bn_bs_0 n20_bs_0 n20_bs_1 n20_bs_2 n10_bs_0 n10_bs_1 n10_bs_2 :bs_w0_0 :bs_w1_0 :bs_w2_0" intLanes=":bs_0_0 :bs_1_0 :bs_8_0 :bs_3_0 :bs_3_1 :bs_5_0 :bs_5_1 :bs_9_0 :bs_c0_0 :bs_c1_0 :bs_c2_0" shape="161.80,10.40 168.20,10.40 168.42,9.29 168.70,8.90 169.09,8.62 169.59,8.46 170.20,8.40 170.20,-8.40 159.80,-8.40 159.80,8.40 160.91,8.62 161.30,8.90 161.58,9.29 161.74,9.79">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011100" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="n00" type="priority" x="0.00" y="0.00" incLanes="n01_n00_0 n01_n00_1 n01_n00_2 n10_n00_0 n10_n00_1 n10_n00_2 :n00_w1_0" intLanes=":n00_0_0 :n00_0_1 :n00_2_0 :n00_4_0 :n00_c0_0" shape="-8.40,8.40 8.40,8.40 8.40,-8.40 3.27,-7.93 -0.93,-6.53 -4.20,-4.20 -6.53,-0.93 -7.93,3.27">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="n01" type="priority" x="0.00" y="110.00" incLanes="n02_n01_0 n02_n01_1 n02_n01_2 n11_n01_0 n11_n01_1 n11_n01_2 n11_n01_3 n00_n01_0 n00_n01_1 n00_n01_2 :n01_w1_0 :n01_w2_0 :n01_w0_0" intLanes=":n01_0_0 :n01_0_1 :n01_2_0 :n01_2_1 :n01_11_0 :n01_11_1 :n01_6_0 :n01_7_0 :n01_7_1 :n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0 :n01_c2_0" shape="-8.40,123.60 8.40,123.60 8.62,122.49 8.90,122.10 9.29,121.82 9.79,121.66 10.40,121.60 10.40,98.40 9.29,98.18 8.90,97.90 8.62,97.51 8.46,97.01 8.40,96.40 -8.40,96.40">
        <request index="0"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="1"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="2"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="5"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="6"  response="10000000000000" foes="11011000001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="9"  response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="10" response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="11" response="00011000001111" foes="00011000111111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000111111100" cont="0"/>
        <request index="13" response="00011110000011" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n02" type="priority" x="0.00" y="220.00" incLanes="n03_n02_0 n03_n02_1 n03_n02_2 n12_n02_0 n12_n02_1 n12_n02_2 n12_n02_3 n01_n02_0 n01_n02_1 n01_n02_2 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_0_1 :n02_2_0 :n02_2_1 :n02_11_0 :n02_11_1 :n02_6_0 :n02_7_0 :n02_7_1 :n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-8.40,233.60 8.40,233.60 8.62,232.49 8.90,232.10 9.29,231.82 9.79,231.66 10.40,231.60 10.40,208.40 9.29,208.18 8.90,207.90 8.62,207.51 8.46,207.01 8.40,206.40 -8.40,206.40">
        <request index="0"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="1"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="2"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="5"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="6"  response="10000000000000" foes="11011000001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="9"  response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="10" response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="11" response="00011000001111" foes="00011000111111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000111111100" cont="0"/>
        <request index="13" response="00011110000011" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n03" type="priority" x="0.00" y="330.00" incLanes="n13_n03_0 n13_n03_1 n13_n03_2 n02_n03_0 n02_n03_1 n02_n03_2 :n03_w1_0" intLanes=":n03_0_0 :n03_0_1 :n03_2_0 :n03_2_1 :n03_c0_0" shape="8.40,338.40 8.40,321.60 -8.40,321.60 -7.93,326.73 -6.53,330.93 -4.20,334.20 -0.93,336.53 3.27,337.93">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="110.00" y="0.00" incLanes="n11_n10_0 n11_n10_1 n11_n10_2 bs_n10_0 bs_n10_1 bs_n10_2 n00_n10_0 n00_n10_1 n00_n10_2 :n10_w1_0 :n10_w2_0 :n10_w0_0" intLanes=":n10_0_0 :n10_1_0 :n10_8_0 :n10_3_0 :n10_3_1 :n10_5_0 :n10_5_1 :n10_9_0 :n10_c0_0 :n10_c1_0 :n10_c2_0" shape="101.60,10.40 118.40,10.40 118.62,9.29 118.90,8.90 119.29,8.62 119.79,8.46 120.40,8.40 120.40,-8.40 99.60,-8.40 99.60,8.40 100.71,8.62 101.10,8.90 101.38,9.29 101.54,9.79">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011000" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="n11" type="traffic_light" x="110.00" y="110.00" incLanes="n12_n11_0 n12_n11_1 n12_n11_2 n21_n11_0 n21_n11_1 n21_n11_2 n21_n11_3 n10_n11_0 n10_n11_1 n10_n11_2 n01_n11_0 n01_n11_1 n01_n11_2 n01_n11_3 :n11_w1_0 :n11_w2_0 :n11_w3_0 :n11_w0_0" intLanes=":n11_18_0 :n11_1_0 :n11_1_1 :n11_19_0 :n11_20_0 :n11_5_0 :n11_5_1 :n11_5_2 :n11_21_0 :n11_22_0 :n11_10_0 :n11_10_1 :n11_23_0 :n11_24_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_25_0 :n11_c0_0 :n11_c1_0 :n11_c2_0 :n11_c3_0" shape="101.60,123.60 118.40,123.60 118.62,122.49 118.90,122.10 119.29,121.82 119.79,121.66 120.40,121.60 120.40,98.40 119.29,98.18 118.90,97.90 118.62,97.51 118.46,97.01 118.40,96.40 101.60,96.40 101.38,97.51 101.10,97.90 100.71,98.18 100.21,98.34 99.60,98.40 99.60,121.60 100.71,121.82 101.10,122.10 101.38,122.49 101.54,122.99">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n12" type="traffic_light" x="110.00" y="220.00" incLanes="n13_n12_0 n13_n12_1 n13_n12_2 bn_n12_0 bn_n12_1 bn_n12_2 bn_n12_3 n11_n12_0 n11_n12_1 n11_n12_2 n02_n12_0 n02_n12_1 n02_n12_2 n02_n12_3 :n12_w1_0 :n12_w2_0 :n12_w3_0 :n12_w0_0" intLanes=":n12_18_0 :n12_1_0 :n12_1_1 :n12_19_0 :n12_20_0 :n12_5_0 :n12_5_1 :n12_5_2 :n12_21_0 :n12_22_0 :n12_10_0 :n12_10_1 :n12_23_0 :n12_24_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_25_0 :n12_c0_0 :n12_c1_0 :n12_c2_0 :n12_c3_0" shape="101.60,233.60 118.40,233.60 118.62,232.49 118.90,232.10 119.29,231.82 119.79,231.66 120.40,231.60 120.40,208.40 119.29,208.18 118.90,207.90 118.62,207.51 118.46,207.01 118.40,206.40 101.60,206.40 101.38,207.51 101.10,207.90 100.71,208.18 100.21,208.34 99.60,208.40 99.60,231.60 100.71,231.82 101.10,232.10 101.38,232.49 101.54,232.99">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n13" type="priority" x="110.00" y="330.00" incLanes="n23_n13_0 n23_n13_1 n23_n13_2 n12_n13_0 n12_n13_1 n12_n13_2 n03_n13_0 n03_n13_1 n03_n13_2 :n13_w1_0 :n13_w2_0 :n13_w0_0" intLanes=":n13_0_0 :n13_0_1 :n13_8_0 :n13_3_0 :n13_4_0 :n13_9_0 :n13_6_0 :n13_6_1 :n13_c0_0 :n13_c1_0 :n13_c2_0" shape="120.40,338.40 120.40,321.60 119.29,321.38 118.90,321.10 118.62,320.71 118.46,320.21 118.40,319.60 101.60,319.60 101.38,320.71 101.10,321.10 100.71,321.38 100.21,321.54 99.60,321.60 99.60,338.40">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="n20" type="priority" x="220.00" y="0.00" incLanes="n21_n20_0 n21_n20_1 n21_n20_2 n30_n20_0 n30_n20_1 n30_n20_2 bs_n20_0 bs_n20_1 bs_n20_2 :n20_w1_0 :n20_w2_0 :n20_w0_0" intLanes=":n20_0_0 :n20_1_0 :n20_8_0 :n20_3_0 :n20_3_1 :n20_5_0 :n20_5_1 :n20_9_0 :n20_c0_0 :n20_c1_0 :n20_c2_0" shape="211.60,10.40 228.40,10.40 228.62,9.29 228.90,8.90 229.29,8.62 229.79,8.46 230.40,8.40 230.40,-8.40 209.60,-8.40 209.60,8.40 210.71,8.62 211.10,8.90 211.38,9.29 211.54,9.79">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011000" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="n21" type="traffic_light" x="220.00" y="110.00" incLanes="n22_n21_0 n22_n21_1 n22_n21_2 n31_n21_0 n31_n21_1 n31_n21_2 n31_n21_3 n20_n21_0 n20_n21_1 n20_n21_2 n11_n21_0 n11_n21_1 n11_n21_2 n11_n21_3 :n21_w1_0 :n21_w2_0 :n21_w3_0 :n21_w0_0" intLanes=":n21_18_0 :n21_1_0 :n21_1_1 :n21_19_0 :n21_20_0 :n21_5_0 :n21_5_1 :n21_5_2 :n21_21_0 :n21_22_0 :n21_10_0 :n21_10_1 :n21_23_0 :n21_24_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_25_0 :n21_c0_0 :n21_c1_0 :n21_c2_0 :n21_c3_0" shape="211.60,123.60 228.40,123.60 228.62,122.49 228.90,122.10 229.29,121.82 229.79,121.66 230.40,121.60 230.40,98.40 229.29,98.18 228.90,97.90 228.62,97.51 228.46,97.01 228.40,96.40 211.60,96.40 211.38,97.51 211.10,97.90 210.71,98.18 210.21,98.34 209.60,98.40 209.60,121.60 210.71,121.82 211.10,122.10 211.38,122.49 211.54,122.99">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n22" type="traffic_light" x="220.00" y="220.00" incLanes="n23_n22_0 n23_n22_1 n23_n22_2 n32_n22_0 n32_n22_1 n32_n22_2 n32_n22_3 n21_n22_0 n21_n22_1 n21_n22_2 bn_n22_0 bn_n22_1 bn_n22_2 bn_n22_3 :n22_w1_0 :n22_w2_0 :n22_w3_0 :n22_w0_0" intLanes=":n22_18_0 :n22_1_0 :n22_1_1 :n22_19_0 :n22_20_0 :n22_5_0 :n22_5_1 :n22_5_2 :n22_21_0 :n22_22_0 :n22_10_0 :n22_10_1 :n22_23_0 :n22_24_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_25_0 :n22_c0_0 :n22_c1_0 :n22_c2_0 :n22_c3_0" shape="211.60,233.60 228.40,233.60 228.62,232.49 228.90,232.10 229.29,231.82 229.79,231.66 230.40,231.60 230.40,208.40 229.29,208.18 228.90,207.90 228.62,207.51 228.46,207.01 228.40,206.40 211.60,206.40 211.38,207.51 211.10,207.90 210.71,208.18 210.21,208.34 209.60,208.40 209.60,231.60 210.71,231.82 211.10,232.10 211.38,232.49 211.54,232.99">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n23" type="priority" x="220.00" y="330.00" incLanes="n33_n23_0 n33_n23_1 n33_n23_2 n22_n23_0 n22_n23_1 n22_n23_2 n13_n23_0 n13_n23_1 n13_n23_2 :n23_w1_0 :n23_w2_0 :n23_w0_0" intLanes=":n23_0_0 :n23_0_1 :n23_8_0 :n23_3_0 :n23_4_0 :n23_9_0 :n23_6_0 :n23_6_1 :n23_c0_0 :n23_c1_0 :n23_c2_0" shape="230.40,338.40 230.40,321.60 229.29,321.38 228.90,321.10 228.62,320.71 228.46,320.21 228.40,319.60 211.60,319.60 211.38,320.71 211.10,321.10 210.71,321.38 210.21,321.54 209.60,321.60 209.60,338.40">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="330.00" y="0.00" incLanes="n31_n30_0 n31_n30_1 n31_n30_2 n20_n30_0 n20_n30_1 n20_n30_2 :n30_w1_0" intLanes=":n30_0_0 :n30_0_1 :n30_2_0 :n30_2_1 :n30_c0_0" shape="321.60,8.40 338.40,8.40 337.93,3.27 336.53,-0.93 334.20,-4.20 330.93,-6.53 326.73,-7.93 321.60,-8.40">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="n31" type="priority" x="330.00" y="110.00" incLanes="n32_n31_0 n32_n31_1 n32_n31_2 n30_n31_0 n30_n31_1 n30_n31_2 n21_n31_0 n21_n31_1 n21_n31_2 n21_n31_3 :n31_w1_0 :n31_w2_0 :n31_w0_0" intLanes=":n31_0_0 :n31_0_1 :n31_2_0 :n31_2_1 :n31_4_0 :n31_4_1 :n31_6_0 :n31_6_1 :n31_11_0 :n31_11_1 :n31_10_0 :n31_c0_0 :n31_c1_0 :n31_c2_0" shape="321.60,123.60 338.40,123.60 338.40,96.40 321.60,96.40 321.38,97.51 321.10,97.90 320.71,98.18 320.21,98.34 319.60,98.40 319.60,121.60 320.71,121.82 321.10,122.10 321.38,122.49 321.54,122.99">
        <request index="0"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="2"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="5"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="6"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="7"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="9"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="10" response="00100000000000" foes="10100011111100" cont="0"/>
        <request index="11" response="00000000111111" foes="00010000111111" cont="0"/>
        <request index="12" response="00000011111100" foes="00001111111100" cont="0"/>
        <request index="13" response="00011100000000" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n32" type="priority" x="330.00" y="220.00" incLanes="n33_n32_0 n33_n32_1 n33_n32_2 n31_n32_0 n31_n32_1 n31_n32_2 n22_n32_0 n22_n32_1 n22_n32_2 n22_n32_3 :n32_w1_0 :n32_w2_0 :n32_w0_0" intLanes=":n32_0_0 :n32_0_1 :n32_2_0 :n32_2_1 :n32_4_0 :n32_4_1 :n32_6_0 :n32_6_1 :n32_11_0 :n32_11_1 :n32_10_0 :n32_c0_0 :n32_c1_0 :n32_c2_0" shape="321.60,233.60 338.40,233.60 338.40,206.40 321.60,206.40 321.38,207.51 321.10,207.90 320.71,208.18 320.21,208.34 319.60,208.40 319.60,231.60 320.71,231.82 321.10,232.10 321.38,232.49 321.54,232.99">
        <request index="0"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="2"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="5"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="6"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="7"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="9"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="10" response="00100000000000" foes="10100011111100" cont="0"/>
        <request index="11" response="00000000111111" foes="00010000111111" cont="0"/>
        <request index="12" response="00000011111100" foes="00001111111100" cont="0"/>
        <request index="13" response="00011100000000" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n33" type="priority" x="330.00" y="330.00" incLanes="n32_n33_0 n32_n33_1 n32_n33_2 n23_n33_0 n23_n33_1 n23_n33_2 :n33_w1_0" intLanes=":n33_0_0 :n33_0_1 :n33_2_0 :n33_4_0 :n33_c0_0" shape="338.40,321.60 321.60,321.60 321.60,338.40 326.73,337.93 330.93,336.53 334.20,334.20 336.53,330.93 337.93,326.73">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>

    <junction id=":bn_11_0" type="internal" x="167.87" y="220.86" incLanes=":bn_3_0 n12_bn_1 n12_bn_2 n12_bn_3" intLanes=":bn_5_0 :bn_5_1 :bn_7_0 :bn_8_0 :bn_8_1 :bn_8_2 :bn_c0_0 :bn_c1_0"/>
    <junction id=":bn_12_0" type="internal" x="162.58" y="210.38" incLanes=":bn_7_0" intLanes=":bn_3_0 :bn_c1_0 :bn_c2_0"/>
    <junction id=":bs_8_0" type="internal" x="167.42" y="6.41" incLanes=":bs_2_0" intLanes=":bs_7_0 :bs_c0_0 :bs_c1_0"/>
    <junction id=":bs_9_0" type="internal" x="162.58" y="-0.90" incLanes=":bs_7_0 n20_bs_1 n20_bs_2" intLanes=":bs_1_0 :bs_2_0 :bs_3_0 :bs_3_1 :bs_c0_0 :bs_c2_0"/>
    <junction id=":n00_4_0" type="internal" x="2.64" y="4.40" incLanes=":n00_2_1" intLanes=":n00_c0_0"/>
    <junction id=":n01_11_0" type="internal" x="6.08" y="119.60" incLanes=":n01_4_0" intLanes=":n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_11_1" type="internal" x="2.24" y="119.60" incLanes=":n01_4_1" intLanes=":n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n02_11_0" type="internal" x="6.08" y="229.60" incLanes=":n02_4_0" intLanes=":n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_11_1" type="internal" x="2.24" y="229.60" incLanes=":n02_4_1" intLanes=":n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n10_8_0" type="internal" x="116.08" y="6.40" incLanes=":n10_2_0" intLanes=":n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_9_0" type="internal" x="104.56" y="-0.89" incLanes=":n10_7_0 bs_n10_1 bs_n10_2" intLanes=":n10_1_0 :n10_3_0 :n10_3_1 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n11_18_0" type="internal" x="103.60" y="119.28" incLanes=":n11_0_0" intLanes=":n11_5_0 :n11_5_1 :n11_5_2 :n11_12_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n11_19_0" type="internal" x="109.11" y="117.34" incLanes=":n11_3_0 n10_n11_1 n10_n11_2" intLanes=":n11_5_0 :n11_5_1 :n11_5_2 :n11_8_0 :n11_9_0 :n11_10_0 :n11_10_1 :n11_14_0 :n11_14_1 :n11_14_2 :n11_17_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_20_0" type="internal" x="116.08" y="119.60" incLanes=":n11_4_0" intLanes=":n11_10_0 :n11_10_1 :n11_17_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_21_0" type="internal" x="116.45" y="110.89" incLanes=":n11_8_0 n01_n11_1 n01_n11_2 n01_n11_3" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_10_0 :n11_10_1 :n11_12_0 :n11_13_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_22_0" type="internal" x="116.40" y="100.72" incLanes=":n11_9_0" intLanes=":n11_3_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_23_0" type="internal" x="110.89" y="102.66" incLanes=":n11_12_0 n12_n11_1 n12_n11_2" intLanes=":n11_0_0 :n11_1_0 :n11_1_1 :n11_5_0 :n11_5_1 :n11_5_2 :n11_8_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_17_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_24_0" type="internal" x="103.92" y="100.40" incLanes=":n11_13_0" intLanes=":n11_1_0 :n11_1_1 :n11_8_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_25_0" type="internal" x="103.55" y="109.11" incLanes=":n11_17_0 n21_n11_1 n21_n11_2 n21_n11_3" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_4_0 :n11_5_0 :n11_5_1 :n11_5_2 :n11_10_0 :n11_10_1 :n11_12_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n12_18_0" type="internal" x="103.60" y="229.28" incLanes=":n12_0_0" intLanes=":n12_5_0 :n12_5_1 :n12_5_2 :n12_12_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n12_19_0" type="internal" x="109.11" y="227.34" incLanes=":n12_3_0 n11_n12_1 n11_n12_2" intLanes=":n12_5_0 :n12_5_1 :n12_5_2 :n12_8_0 :n12_9_0 :n12_10_0 :n12_10_1 :n12_14_0 :n12_14_1 :n12_14_2 :n12_17_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_20_0" type="internal" x="116.08" y="229.60" incLanes=":n12_4_0" intLanes=":n12_10_0 :n12_10_1 :n12_17_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_21_0" type="internal" x="116.45" y="220.89" incLanes=":n12_8_0 n02_n12_1 n02_n12_2 n02_n12_3" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_10_0 :n12_10_1 :n12_12_0 :n12_13_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_22_0" type="internal" x="116.40" y="210.72" incLanes=":n12_9_0" intLanes=":n12_3_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_23_0" type="internal" x="110.89" y="212.66" incLanes=":n12_12_0 n13_n12_1 n13_n12_2" intLanes=":n12_0_0 :n12_1_0 :n12_1_1 :n12_5_0 :n12_5_1 :n12_5_2 :n12_8_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_17_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_24_0" type="internal" x="103.92" y="210.40" incLanes=":n12_13_0" intLanes=":n12_1_0 :n12_1_1 :n12_8_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_25_0" type="internal" x="103.55" y="219.11" incLanes=":n12_17_0 bn_n12_1 bn_n12_2 bn_n12_3" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_4_0 :n12_5_0 :n12_5_1 :n12_5_2 :n12_10_0 :n12_10_1 :n12_12_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n13_8_0" type="internal" x="115.44" y="330.89" incLanes=":n13_2_0 n03_n13_1 n03_n13_2" intLanes=":n13_4_0 :n13_6_0 :n13_6_1 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_9_0" type="internal" x="103.92" y="323.60" incLanes=":n13_5_0" intLanes=":n13_c1_0 :n13_c2_0"/>
    <junction id=":n20_8_0" type="internal" x="226.08" y="6.40" incLanes=":n20_2_0" intLanes=":n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_9_0" type="internal" x="214.56" y="-0.89" incLanes=":n20_7_0 n30_n20_1 n30_n20_2" intLanes=":n20_1_0 :n20_3_0 :n20_3_1 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_18_0" type="internal" x="213.60" y="119.28" incLanes=":n21_0_0" intLanes=":n21_5_0 :n21_5_1 :n21_5_2 :n21_12_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n21_19_0" type="internal" x="219.11" y="117.34" incLanes=":n21_3_0 n20_n21_1 n20_n21_2" intLanes=":n21_5_0 :n21_5_1 :n21_5_2 :n21_8_0 :n21_9_0 :n21_10_0 :n21_10_1 :n21_14_0 :n21_14_1 :n21_14_2 :n21_17_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_20_0" type="internal" x="226.08" y="119.60" incLanes=":n21_4_0" intLanes=":n21_10_0 :n21_10_1 :n21_17_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_21_0" type="internal" x="226.45" y="110.89" incLanes=":n21_8_0 n11_n21_1 n11_n21_2 n11_n21_3" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_10_0 :n21_10_1 :n21_12_0 :n21_13_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_22_0" type="internal" x="226.40" y="100.72" incLanes=":n21_9_0" intLanes=":n21_3_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_23_0" type="internal" x="220.89" y="102.66" incLanes=":n21_12_0 n22_n21_1 n22_n21_2" intLanes=":n21_0_0 :n21_1_0 :n21_1_1 :n21_5_0 :n21_5_1 :n21_5_2 :n21_8_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_17_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_24_0" type="internal" x="213.92" y="100.40" incLanes=":n21_13_0" intLanes=":n21_1_0 :n21_1_1 :n21_8_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_25_0" type="internal" x="213.55" y="109.11" incLanes=":n21_17_0 n31_n21_1 n31_n21_2 n31_n21_3" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_4_0 :n21_5_0 :n21_5_1 :n21_5_2 :n21_10_0 :n21_10_1 :n21_12_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n22_18_0" type="internal" x="213.60" y="229.28" incLanes=":n22_0_0" intLanes=":n22_5_0 :n22_5_1 :n22_5_2 :n22_12_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n22_19_0" type="internal" x="219.11" y="227.34" incLanes=":n22_3_0 n21_n22_1 n21_n22_2" intLanes=":n22_5_0 :n22_5_1 :n22_5_2 :n22_8_0 :n22_9_0 :n22_10_0 :n22_10_1 :n22_14_0 :n22_14_1 :n22_14_2 :n22_17_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_20_0" type="internal" x="226.08" y="229.60" incLanes=":n22_4_0" intLanes=":n22_10_0 :n22_10_1 :n22_17_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_21_0" type="internal" x="226.45" y="220.89" incLanes=":n22_8_0 bn_n22_1 bn_n22_2 bn_n22_3" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_10_0 :n22_10_1 :n22_12_0 :n22_13_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_22_0" type="internal" x="226.40" y="210.72" incLanes=":n22_9_0" intLanes=":n22_3_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_23_0" type="internal" x="220.89" y="212.66" incLanes=":n22_12_0 n23_n22_1 n23_n22_2" intLanes=":n22_0_0 :n22_1_0 :n22_1_1 :n22_5_0 :n22_5_1 :n22_5_2 :n22_8_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_17_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_24_0" type="internal" x="213.92" y="210.40" incLanes=":n22_13_0" intLanes=":n22_1_0 :n22_1_1 :n22_8_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_25_0" type="internal" x="213.55" y="219.11" incLanes=":n22_17_0 n32_n22_1 n32_n22_2 n32_n22_3" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_4_0 :n22_5_0 :n22_5_1 :n22_5_2 :n22_10_0 :n22_10_1 :n22_12_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n23_8_0" type="internal" x="225.44" y="330.89" incLanes=":n23_2_0 n13_n23_1 n13_n23_2" intLanes=":n23_4_0 :n23_6_0 :n23_6_1 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_9_0" type="internal" x="213.92" y="323.60" incLanes=":n23_5_0" intLanes=":n23_c1_0 :n23_c2_0"/>
    <junction id=":n31_11_0" type="internal" x="323.92" y="100.40" incLanes=":n31_8_0" intLanes=":n31_2_0 :n31_2_1 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n31_11_1" type="internal" x="327.76" y="100.40" incLanes=":n31_8_1" intLanes=":n31_2_0 :n31_2_1 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n32_11_0" type="internal" x="323.92" y="210.40" incLanes=":n32_8_0" intLanes=":n32_2_0 :n32_2_1 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_11_1" type="internal" x="327.76" y="210.40" incLanes=":n32_8_1" intLanes=":n32_2_0 :n32_2_1 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n33_4_0" type="internal" x="327.36" y="325.60" incLanes=":n33_2_1" intLanes=":n33_c0_0"/>

    <connection from="bn_bs" to="bs_n10" fromLane="0" toLane="1" via=":bs_0_0" dir="r" state="m"/>
    <connection from="bn_bs" to="bs_n20" fromLane="0" toLane="2" via=":bs_1_0" dir="l" state="m"/>
    <connection from="bn_n12" to="n12_n13" fromLane="1" toLane="1" via=":n12_4_0" tl="n12" linkIndex="4" dir="r" state="o"/>
    <connection from="bn_n12" to="n12_n02" fromLane="1" toLane="1" via=":n12_5_0" tl="n12" linkIndex="5" dir="s" state="o"/>
    <connection from="bn_n12" to="n12_n02" fromLane="2" toLane="2" via=":n12_5_1" tl="n12" linkIndex="6" dir="s" state="o"/>
    <connection from="bn_n12" to="n12_n02" fromLane="3" toLane="3" via=":n12_5_2" tl="n12" linkIndex="7" dir="s" state="o"/>
    <connection from="bn_n12" to="n12_n11" fromLane="3" toLane="2" via=":n12_8_0" tl="n12" linkIndex="8" dir="l" state="o"/>
    <connection from="bn_n22" to="n22_n21" fromLane="1" toLane="1" via=":n22_13_0" tl="n22" linkIndex="13" dir="r" state="o"/>
    <connection from="bn_n22" to="n22_n32" fromLane="1" toLane="1" via=":n22_14_0" tl="n22" linkIndex="14" dir="s" state="o"/>
    <connection from="bn_n22" to="n22_n32" fromLane="2" toLane="2" via=":n22_14_1" tl="n22" linkIndex="15" dir="s" state="o"/>
    <connection from="bn_n22" to="n22_n32" fromLane="3" toLane="3" via=":n22_14_2" tl="n22" linkIndex="16" dir="s" state="o"/>
    <connection from="bn_n22" to="n22_n23" fromLane="3" toLane="2" via=":n22_17_0" tl="n22" linkIndex="17" dir="l" state="o"/>
    <connection from="bs_bn" to="bn_n22" fromLane="0" toLane="1" via=":bn_4_0" dir="r" state="m"/>
    <connection from="bs_bn" to="bn_n12" fromLane="0" toLane="2" via=":bn_5_0" dir="l" state="m"/>
    <connection from="bs_bn" to="bn_n12" fromLane="0" toLane="3" via=":bn_5_1" dir="l" state="m"/>
    <connection from="bs_n10" to="n10_n11" fromLane="1" toLane="1" via=":n10_2_0" dir="r" state="m"/>
    <connection from="bs_n10" to="n10_n00" fromLane="1" toLane="1" via=":n10_3_0" dir="s" state="M"/>
    <connection from="bs_n10" to="n10_n00" fromLane="2" toLane="2" via=":n10_3_1" dir="s" state="M"/>
    <connection from="bs_n20" to="n20_n30" fromLane="1" toLane="1" via=":n20_5_0" dir="s" state="M"/>
    <connection from="bs_n20" to="n20_n30" fromLane="2" toLane="2" via=":n20_5_1" dir="s" state="M"/>
    <connection from="bs_n20" to="n20_n21" fromLane="2" toLane="2" via=":n20_7_0" dir="l" state="m"/>
    <connection from="n00_n01" to="n01_n11" fromLane="1" toLane="1" via=":n01_7_0" dir="r" state="m"/>
    <connection from="n00_n01" to="n01_n11" fromLane="2" toLane="2" via=":n01_7_1" dir="r" state="m"/>
    <connection from="n00_n01" to="n01_n02" fromLane="2" toLane="1" via=":n01_9_0" dir="s" state="m"/>
    <connection from="n00_n01" to="n01_n02" fromLane="2" toLane="2" via=":n01_9_1" dir="s" state="m"/>
    <connection from="n00_n10" to="n10_bs" fromLane="1" toLane="1" via=":n10_5_0" dir="s" state="M"/>
    <connection from="n00_n10" to="n10_bs" fromLane="2" toLane="2" via=":n10_5_1" dir="s" state="M"/>
    <connection from="n00_n10" to="n10_n11" fromLane="2" toLane="2" via=":n10_7_0" dir="l" state="m"/>
    <connection from="n01_n00" to="n00_n10" fromLane="1" toLane="1" via=":n00_0_0" dir="l" state="M"/>
    <connection from="n01_n00" to="n00_n10" fromLane="2" toLane="2" via=":n00_0_1" dir="l" state="M"/>
    <connection from="n01_n02" to="n02_n12" fromLane="1" toLane="1" via=":n02_7_0" dir="r" state="m"/>
    <connection from="n01_n02" to="n02_n12" fromLane="2" toLane="2" via=":n02_7_1" dir="r" state="m"/>
    <connection from="n01_n02" to="n02_n03" fromLane="2" toLane="1" via=":n02_9_0" dir="s" state="m"/>
    <connection from="n01_n02" to="n02_n03" fromLane="2" toLane="2" via=":n02_9_1" dir="s" state="m"/>
    <connection from="n01_n11" to="n11_n10" fromLane="1" toLane="1" via=":n11_13_0" tl="n11" linkIndex="13" dir="r" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="1" toLane="1" via=":n11_14_0" tl="n11" linkIndex="14" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="2" toLane="2" via=":n11_14_1" tl="n11" linkIndex="15" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="3" toLane="3" via=":n11_14_2" tl="n11" linkIndex="16" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n12" fromLane="3" toLane="2" via=":n11_17_0" tl="n11" linkIndex="17" dir="l" state="o"/>
    <connection from="n02_n01" to="n01_n00" fromLane="1" toLane="1" via=":n01_0_0" dir="s" state="m"/>
    <connection from="n02_n01" to="n01_n00" fromLane="2" toLane="2" via=":n01_0_1" dir="s" state="m"/>
    <connection from="n02_n01" to="n01_n11" fromLane="2" toLane="2" via=":n01_2_0" dir="l" state="m"/>
    <connection from="n02_n01" to="n01_n11" fromLane="2" toLane="3" via=":n01_2_1" dir="l" state="m"/>
    <connection from="n02_n03" to="n03_n13" fromLane="1" toLane="1" via=":n03_2_0" dir="r" state="m"/>
    <connection from="n02_n03" to="n03_n13" fromLane="2" toLane="2" via=":n03_2_1" dir="r" state="m"/>
    <connection from="n02_n12" to="n12_n11" fromLane="1" toLane="1" via=":n12_13_0" tl="n12" linkIndex="13" dir="r" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="1" toLane="1" via=":n12_14_0" tl="n12" linkIndex="14" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="2" toLane="2" via=":n12_14_1" tl="n12" linkIndex="15" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="3" toLane="3" via=":n12_14_2" tl="n12" linkIndex="16" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_n13" fromLane="3" toLane="2" via=":n12_17_0" tl="n12" linkIndex="17" dir="l" state="o"/>
    <connection from="n03_n02" to="n02_n01" fromLane="1" toLane="1" via=":n02_0_0" dir="s" state="m"/>
    <connection from="n03_n02" to="n02_n01" fromLane="2" toLane="2" via=":n02_0_1" dir="s" state="m"/>
    <connection from="n03_n02" to="n02_n12" fromLane="2" toLane="2" via=":n02_2_0" dir="l" state="m"/>
    <connection from="n03_n02" to="n02_n12" fromLane="2" toLane="3" via=":n02_2_1" dir="l" state="m"/>
    <connection from="n03_n13" to="n13_n12" fromLane="1" toLane="1" via=":n13_5_0" dir="r" state="m"/>
    <connection from="n03_n13" to="n13_n23" fromLane="1" toLane="1" via=":n13_6_0" dir="s" state="M"/>
    <connection from="n03_n13" to="n13_n23" fromLane="2" toLane="2" via=":n13_6_1" dir="s" state="M"/>
    <connection from="n10_bs" to="bs_n20" fromLane="1" toLane="1" via=":bs_5_0" dir="s" state="M"/>
    <connection from="n10_bs" to="bs_n20" fromLane="2" toLane="2" via=":bs_5_1" dir="s" state="M"/>
    <connection from="n10_bs" to="bs_bn" fromLane="2" toLane="0" via=":bs_7_0" dir="l" state="m"/>
    <connection from="n10_n00" to="n00_n01" fromLane="1" toLane="1" via=":n00_2_0" dir="r" state="m"/>
    <connection from="n10_n00" to="n00_n01" fromLane="2" toLane="2" via=":n00_2_1" dir="r" state="m"/>
    <connection from="n10_n11" to="n11_n21" fromLane="1" toLane="1" via=":n11_9_0" tl="n11" linkIndex="9" dir="r" state="o"/>
    <connection from="n10_n11" to="n11_n12" fromLane="1" toLane="1" via=":n11_10_0" tl="n11" linkIndex="10" dir="s" state="o"/>
    <connection from="n10_n11" to="n11_n12" fromLane="2" toLane="2" via=":n11_10_1" tl="n11" linkIndex="11" dir="s" state="o"/>
    <connection from="n10_n11" to="n11_n01" fromLane="2" toLane="3" via=":n11_12_0" tl="n11" linkIndex="12" dir="l" state="o"/>
    <connection from="n11_n01" to="n01_n02" fromLane="1" toLane="1" via=":n01_4_0" dir="r" state="m"/>
    <connection from="n11_n01" to="n01_n02" fromLane="2" toLane="2" via=":n01_4_1" dir="r" state="m"/>
    <connection from="n11_n01" to="n01_n00" fromLane="3" toLane="2" via=":n01_6_0" dir="l" state="m"/>
    <connection from="n11_n10" to="n10_n00" fromLane="1" toLane="1" via=":n10_0_0" dir="r" state="m"/>
    <connection from="n11_n10" to="n10_bs" fromLane="2" toLane="2" via=":n10_1_0" dir="l" state="m"/>
    <connection from="n11_n12" to="n12_bn" fromLane="1" toLane="1" via=":n12_9_0" tl="n12" linkIndex="9" dir="r" state="o"/>
    <connection from="n11_n12" to="n12_n13" fromLane="1" toLane="1" via=":n12_10_0" tl="n12" linkIndex="10" dir="s" state="o"/>
    <connection from="n11_n12" to="n12_n13" fromLane="2" toLane="2" via=":n12_10_1" tl="n12" linkIndex="11" dir="s" state="o"/>
    <connection from="n11_n12" to="n12_n02" fromLane="2" toLane="3" via=":n12_12_0" tl="n12" linkIndex="12" dir="l" state="o"/>
    <connection from="n11_n21" to="n21_n20" fromLane="1" toLane="1" via=":n21_13_0" tl="n21" linkIndex="13" dir="r" state="o"/>
    <connection from="n11_n21" to="n21_n31" fromLane="1" toLane="1" via=":n21_14_0" tl="n21" linkIndex="14" dir="s" state="o"/>
    <connection from="n11_n21" to="n21_n31" fromLane="2" toLane="2" via=":n21_14_1" tl="n21" linkIndex="15" dir="s" state="o"/>
    <connection from="n11_n21" to="n21_n31" fromLane="3" toLane="3" via=":n21_14_2" tl="n21" linkIndex="16" dir="s" state="o"/>
    <connection from="n11_n21" to="n21_n22" fromLane="3" toLane="2" via=":n21_17_0" tl="n21" linkIndex="17" dir="l" state="o"/>
    <connection from="n12_bn" to="bn_bs" fromLane="1" toLane="0" via=":bn_7_0" dir="r" state="m"/>
    <connection from="n12_bn" to="bn_n22" fromLane="1" toLane="1" via=":bn_8_0" dir="s" state="M"/>
    <connection from="n12_bn" to="bn_n22" fromLane="2" toLane="2" via=":bn_8_1" dir="s" state="M"/>
    <connection from="n12_bn" to="bn_n22" fromLane="3" toLane="3" via=":bn_8_2" dir="s" state="M"/>
    <connection from="n12_n02" to="n02_n03" fromLane="1" toLane="1" via=":n02_4_0" dir="r" state="m"/>
    <connection from="n12_n02" to="n02_n03" fromLane="2" toLane="2" via=":n02_4_1" dir="r" state="m"/>
    <connection from="n12_n02" to="n02_n01" fromLane="3" toLane="2" via=":n02_6_0" dir="l" state="m"/>
    <connection from="n12_n11" to="n11_n01" fromLane="1" toLane="1" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="o"/>
    <connection from="n12_n11" to="n11_n10" fromLane="1" toLane="1" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="o"/>
    <connection from="n12_n11" to="n11_n10" fromLane="2" toLane="2" via=":n11_1_1" tl="n11" linkIndex="2" dir="s" state="o"/>
    <connection from="n12_n11" to="n11_n21" fromLane="2" toLane="3" via=":n11_3_0" tl="n11" linkIndex="3" dir="l" state="o"/>
    <connection from="n12_n13" to="n13_n23" fromLane="1" toLane="1" via=":n13_3_0" dir="r" state="m"/>
    <connection from="n12_n13" to="n13_n03" fromLane="2" toLane="2" via=":n13_4_0" dir="l" state="m"/>
    <connection from="n13_n03" to="n03_n02" fromLane="1" toLane="1" via=":n03_0_0" dir="l" state="M"/>
    <connection from="n13_n03" to="n03_n02" fromLane="2" toLane="2" via=":n03_0_1" dir="l" state="M"/>
    <connection from="n13_n12" to="n12_n02" fromLane="1" toLane="1" via=":n12_0_0" tl="n12" linkIndex="0" dir="r" state="o"/>
    <connection from="n13_n12" to="n12_n11" fromLane="1" toLane="1" via=":n12_1_0" tl="n12" linkIndex="1" dir="s" state="o"/>
    <connection from="n13_n12" to="n12_n11" fromLane="2" toLane="2" via=":n12_1_1" tl="n12" linkIndex="2" dir="s" state="o"/>
    <connection from="n13_n12" to="n12_bn" fromLane="2" toLane="3" via=":n12_3_0" tl="n12" linkIndex="3" dir="l" state="o"/>
    <connection from="n13_n23" to="n23_n22" fromLane="1" toLane="1" via=":n23_5_0" dir="r" state="m"/>
    <connection from="n13_n23" to="n23_n33" fromLane="1" toLane="1" via=":n23_6_0" dir="s" state="M"/>
    <connection from="n13_n23" to="n23_n33" fromLane="2" toLane="2" via=":n23_6_1" dir="s" state="M"/>
    <connection from="n20_bs" to="bs_bn" fromLane="1" toLane="0" via=":bs_2_0" dir="r" state="m"/>
    <connection from="n20_bs" to="bs_n10" fromLane="1" toLane="1" via=":bs_3_0" dir="s" state="M"/>
    <connection from="n20_bs" to="bs_n10" fromLane="2" toLane="2" via=":bs_3_1" dir="s" state="M"/>
    <connection from="n20_n21" to="n21_n31" fromLane="1" toLane="1" via=":n21_9_0" tl="n21" linkIndex="9" dir="r" state="o"/>
    <connection from="n20_n21" to="n21_n22" fromLane="1" toLane="1" via=":n21_10_0" tl="n21" linkIndex="10" dir="s" state="o"/>
    <connection from="n20_n21" to="n21_n22" fromLane="2" toLane="2" via=":n21_10_1" tl="n21" linkIndex="11" dir="s" state="o"/>
    <connection from="n20_n21" to="n21_n11" fromLane="2" toLane="3" via=":n21_12_0" tl="n21" linkIndex="12" dir="l" state="o"/>
    <connection from="n20_n30" to="n30_n31" fromLane="1" toLane="1" via=":n30_2_0" dir="l" state="m"/>
    <connection from="n20_n30" to="n30_n31" fromLane="2" toLane="2" via=":n30_2_1" dir="l" state="m"/>
    <connection from="n21_n11" to="n11_n12" fromLane="1" toLane="1" via=":n11_4_0" tl="n11" linkIndex="4" dir="r" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="1" toLane="1" via=":n11_5_0" tl="n11" linkIndex="5" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="2" toLane="2" via=":n11_5_1" tl="n11" linkIndex="6" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="3" toLane="3" via=":n11_5_2" tl="n11" linkIndex="7" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n10" fromLane="3" toLane="2" via=":n11_8_0" tl="n11" linkIndex="8" dir="l" state="o"/>
    <connection from="n21_n20" to="n20_bs" fromLane="1" toLane="1" via=":n20_0_0" dir="r" state="m"/>
    <connection from="n21_n20" to="n20_n30" fromLane="2" toLane="2" via=":n20_1_0" dir="l" state="m"/>
    <connection from="n21_n22" to="n22_n32" fromLane="1" toLane="1" via=":n22_9_0" tl="n22" linkIndex="9" dir="r" state="o"/>
    <connection from="n21_n22" to="n22_n23" fromLane="1" toLane="1" via=":n22_10_0" tl="n22" linkIndex="10" dir="s" state="o"/>
    <connection from="n21_n22" to="n22_n23" fromLane="2" toLane="2" via=":n22_10_1" tl="n22" linkIndex="11" dir="s" state="o"/>
    <connection from="n21_n22" to="n22_bn" fromLane="2" toLane="3" via=":n22_12_0" tl="n22" linkIndex="12" dir="l" state="o"/>
    <connection from="n21_n31" to="n31_n30" fromLane="1" toLane="1" via=":n31_8_0" dir="r" state="m"/>
    <connection from="n21_n31" to="n31_n30" fromLane="2" toLane="2" via=":n31_8_1" dir="r" state="m"/>
    <connection from="n21_n31" to="n31_n32" fromLane="3" toLane="2" via=":n31_10_0" dir="l" state="m"/>
    <connection from="n22_bn" to="bn_n12" fromLane="1" toLane="1" via=":bn_0_0" dir="s" state="M"/>
    <connection from="n22_bn" to="bn_n12" fromLane="2" toLane="2" via=":bn_0_1" dir="s" state="M"/>
    <connection from="n22_bn" to="bn_n12" fromLane="3" toLane="3" via=":bn_0_2" dir="s" state="M"/>
    <connection from="n22_bn" to="bn_bs" fromLane="3" toLane="0" via=":bn_3_0" dir="l" state="m"/>
    <connection from="n22_n21" to="n21_n11" fromLane="1" toLane="1" via=":n21_0_0" tl="n21" linkIndex="0" dir="r" state="o"/>
    <connection from="n22_n21" to="n21_n20" fromLane="1" toLane="1" via=":n21_1_0" tl="n21" linkIndex="1" dir="s" state="o"/>
    <connection from="n22_n21" to="n21_n20" fromLane="2" toLane="2" via=":n21_1_1" tl="n21" linkIndex="2" dir="s" state="o"/>
    <connection from="n22_n21" to="n21_n31" fromLane="2" toLane="3" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="n22_n23" to="n23_n33" fromLane="1" toLane="1" via=":n23_3_0" dir="r" state="m"/>
    <connection from="n22_n23" to="n23_n13" fromLane="2" toLane="2" via=":n23_4_0" dir="l" state="m"/>
    <connection from="n22_n32" to="n32_n31" fromLane="1" toLane="1" via=":n32_8_0" dir="r" state="m"/>
    <connection from="n22_n32" to="n32_n31" fromLane="2" toLane="2" via=":n32_8_1" dir="r" state="m"/>
    <connection from="n22_n32" to="n32_n33" fromLane="3" toLane="2" via=":n32_10_0" dir="l" state="m"/>
    <connection from="n23_n13" to="n13_n03" fromLane="1" toLane="1" via=":n13_0_0" dir="s" state="M"/>
    <connection from="n23_n13" to="n13_n03" fromLane="2" toLane="2" via=":n13_0_1" dir="s" state="M"/>
    <connection from="n23_n13" to="n13_n12" fromLane="2" toLane="2" via=":n13_2_0" dir="l" state="m"/>
    <connection from="n23_n22" to="n22_bn" fromLane="1" toLane="1" via=":n22_0_0" tl="n22" linkIndex="0" dir="r" state="o"/>
    <connection from="n23_n22" to="n22_n21" fromLane="1" toLane="1" via=":n22_1_0" tl="n22" linkIndex="1" dir="s" state="o"/>
    <connection from="n23_n22" to="n22_n21" fromLane="2" toLane="2" via=":n22_1_1" tl="n22" linkIndex="2" dir="s" state="o"/>
    <connection from="n23_n22" to="n22_n32" fromLane="2" toLane="3" via=":n22_3_0" tl="n22" linkIndex="3" dir="l" state="o"/>
    <connection from="n23_n33" to="n33_n32" fromLane="1" toLane="1" via=":n33_2_0" dir="r" state="m"/>
    <connection from="n23_n33" to="n33_n32" fromLane="2" toLane="2" via=":n33_2_1" dir="r" state="m"/>
    <connection from="n30_n20" to="n20_n21" fromLane="1" toLane="1" via=":n20_2_0" dir="r" state="m"/>
    <connection from="n30_n20" to="n20_bs" fromLane="1" toLane="1" via=":n20_3_0" dir="s" state="M"/>
    <connection from="n30_n20" to="n20_bs" fromLane="2" toLane="2" via=":n20_3_1" dir="s" state="M"/>
    <connection from="n30_n31" to="n31_n32" fromLane="1" toLane="1" via=":n31_4_0" dir="s" state="m"/>
    <connection from="n30_n31" to="n31_n32" fromLane="2" toLane="2" via=":n31_4_1" dir="s" state="m"/>
    <connection from="n30_n31" to="n31_n21" fromLane="2" toLane="2" via=":n31_6_0" dir="l" state="m"/>
    <connection from="n30_n31" to="n31_n21" fromLane="2" toLane="3" via=":n31_6_1" dir="l" state="m"/>
    <connection from="n31_n21" to="n21_n22" fromLane="1" toLane="1" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="n31_n21" to="n21_n11" fromLane="1" toLane="1" via=":n21_5_0" tl="n21" linkIndex="5" dir="s" state="o"/>
    <connection from="n31_n21" to="n21_n11" fromLane="2" toLane="2" via=":n21_5_1" tl="n21" linkIndex="6" dir="s" state="o"/>
    <connection from="n31_n21" to="n21_n11" fromLane="3" toLane="3" via=":n21_5_2" tl="n21" linkIndex="7" dir="s" state="o"/>
    <connection from="n31_n21" to="n21_n20" fromLane="3" toLane="2" via=":n21_8_0" tl="n21" linkIndex="8" dir="l" state="o"/>
    <connection from="n31_n30" to="n30_n20" fromLane="1" toLane="1" via=":n30_0_0" dir="r" state="M"/>
    <connection from="n31_n30" to="n30_n20" fromLane="2" toLane="2" via=":n30_0_1" dir="r" state="M"/>
    <connection from="n31_n32" to="n32_n33" fromLane="1" toLane="1" via=":n32_4_0" dir="s" state="m"/>
    <connection from="n31_n32" to="n32_n33" fromLane="2" toLane="2" via=":n32_4_1" dir="s" state="m"/>
    <connection from="n31_n32" to="n32_n22" fromLane="2" toLane="2" via=":n32_6_0" dir="l" state="m"/>
    <connection from="n31_n32" to="n32_n22" fromLane="2" toLane="3" via=":n32_6_1" dir="l" state="m"/>
    <connection from="n32_n22" to="n22_n23" fromLane="1" toLane="1" via=":n22_4_0" tl="n22" linkIndex="4" dir="r" state="o"/>
    <connection from="n32_n22" to="n22_bn" fromLane="1" toLane="1" via=":n22_5_0" tl="n22" linkIndex="5" dir="s" state="o"/>
    <connection from="n32_n22" to="n22_bn" fromLane="2" toLane="2" via=":n22_5_1" tl="n22" linkIndex="6" dir="s" state="o"/>
    <connection from="n32_n22" to="n22_bn" fromLane="3" toLane="3" via=":n22_5_2" tl="n22" linkIndex="7" dir="s" state="o"/>
    <connection from="n32_n22" to="n22_n21" fromLane="3" toLane="2" via=":n22_8_0" tl="n22" linkIndex="8" dir="l" state="o"/>
    <connection from="n32_n31" to="n31_n21" fromLane="1" toLane="1" via=":n31_0_0" dir="r" state="m"/>
    <connection from="n32_n31" to="n31_n21" fromLane="2" toLane="2" via=":n31_0_1" dir="r" state="m"/>
    <connection from="n32_n31" to="n31_n30" fromLane="2" toLane="1" via=":n31_2_0" dir="s" state="m"/>
    <connection from="n32_n31" to="n31_n30" fromLane="2" toLane="2" via=":n31_2_1" dir="s" state="m"/>
    <connection from="n32_n33" to="n33_n23" fromLane="1" toLane="1" via=":n33_0_0" dir="l" state="M"/>
    <connection from="n32_n33" to="n33_n23" fromLane="2" toLane="2" via=":n33_0_1" dir="l" state="M"/>
    <connection from="n33_n23" to="n23_n13" fromLane="1" toLane="1" via=":n23_0_0" dir="s" state="M"/>
    <connection from="n33_n23" to="n23_n13" fromLane="2" toLane="2" via=":n23_0_1" dir="s" state="M"/>
    <connection from="n33_n23" to="n23_n22" fromLane="2" toLane="2" via=":n23_2_0" dir="l" state="m"/>
    <connection from="n33_n32" to="n32_n22" fromLane="1" toLane="1" via=":n32_0_0" dir="r" state="m"/>
    <connection from="n33_n32" to="n32_n22" fromLane="2" toLane="2" via=":n32_0_1" dir="r" state="m"/>
    <connection from="n33_n32" to="n32_n31" fromLane="2" toLane="1" via=":n32_2_0" dir="s" state="m"/>
    <connection from="n33_n32" to="n32_n31" fromLane="2" toLane="2" via=":n32_2_1" dir="s" state="m"/>

    <connection from=":bn_0" to="bn_n12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bn_0" to="bn_n12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bn_0" to="bn_n12" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":bn_3" to="bn_bs" fromLane="0" toLane="0" via=":bn_11_0" dir="l" state="m"/>
    <connection from=":bn_11" to="bn_bs" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":bn_4" to="bn_n22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":bn_5" to="bn_n12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":bn_5" to="bn_n12" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":bn_7" to="bn_bs" fromLane="0" toLane="0" via=":bn_12_0" dir="r" state="m"/>
    <connection from=":bn_12" to="bn_bs" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":bn_8" to="bn_n22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bn_8" to="bn_n22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bn_8" to="bn_n22" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":bs_0" to="bs_n10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":bs_1" to="bs_n20" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":bs_2" to="bs_bn" fromLane="0" toLane="0" via=":bs_8_0" dir="r" state="m"/>
    <connection from=":bs_8" to="bs_bn" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":bs_3" to="bs_n10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bs_3" to="bs_n10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bs_5" to="bs_n20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bs_5" to="bs_n20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bs_7" to="bs_bn" fromLane="0" toLane="0" via=":bs_9_0" dir="l" state="m"/>
    <connection from=":bs_9" to="bs_bn" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":n00_0" to="n00_n10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n00_0" to="n00_n10" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n00_2" to="n00_n01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n00_2" to="n00_n01" fromLane="1" toLane="2" via=":n00_4_0" dir="r" state="m"/>
    <connection from=":n00_4" to="n00_n01" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":n01_0" to="n01_n00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n01_0" to="n01_n00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n01_2" to="n01_n11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n01_2" to="n01_n11" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n01_4" to="n01_n02" fromLane="0" toLane="1" via=":n01_11_0" dir="r" state="m"/>
    <connection from=":n01_11" to="n01_n02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n01_4" to="n01_n02" fromLane="1" toLane="2" via=":n01_11_1" dir="r" state="m"/>
    <connection from=":n01_11" to="n01_n02" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n01_6" to="n01_n00" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n01_7" to="n01_n11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n01_7" to="n01_n11" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n01_9" to="n01_n02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n01_9" to="n01_n02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n02_0" to="n02_n01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_0" to="n02_n01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n02_2" to="n02_n12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n02_2" to="n02_n12" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n02_4" to="n02_n03" fromLane="0" toLane="1" via=":n02_11_0" dir="r" state="m"/>
    <connection from=":n02_11" to="n02_n03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_4" to="n02_n03" fromLane="1" toLane="2" via=":n02_11_1" dir="r" state="m"/>
    <connection from=":n02_11" to="n02_n03" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n02_6" to="n02_n01" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n02_7" to="n02_n12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n02_7" to="n02_n12" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n02_9" to="n02_n03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_9" to="n02_n03" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n03_0" to="n03_n02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n03_0" to="n03_n02" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n03_2" to="n03_n13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n03_2" to="n03_n13" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n10_0" to="n10_n00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n10_1" to="n10_bs" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n10_2" to="n10_n11" fromLane="0" toLane="1" via=":n10_8_0" dir="r" state="m"/>
    <connection from=":n10_8" to="n10_n11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n10_3" to="n10_n00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_3" to="n10_n00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n10_5" to="n10_bs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_5" to="n10_bs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n10_7" to="n10_n11" fromLane="0" toLane="2" via=":n10_9_0" dir="l" state="m"/>
    <connection from=":n10_9" to="n10_n11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n11_0" to="n11_n01" fromLane="0" toLane="1" via=":n11_18_0" dir="r" state="m"/>
    <connection from=":n11_18" to="n11_n01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_1" to="n11_n10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_1" to="n11_n10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_3" to="n11_n21" fromLane="0" toLane="3" via=":n11_19_0" dir="l" state="m"/>
    <connection from=":n11_19" to="n11_n21" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n11_4" to="n11_n12" fromLane="0" toLane="1" via=":n11_20_0" dir="r" state="m"/>
    <connection from=":n11_20" to="n11_n12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_5" to="n11_n01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_5" to="n11_n01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_5" to="n11_n01" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n11_8" to="n11_n10" fromLane="0" toLane="2" via=":n11_21_0" dir="l" state="m"/>
    <connection from=":n11_21" to="n11_n10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n11_9" to="n11_n21" fromLane="0" toLane="1" via=":n11_22_0" dir="r" state="m"/>
    <connection from=":n11_22" to="n11_n21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_10" to="n11_n12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_10" to="n11_n12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_12" to="n11_n01" fromLane="0" toLane="3" via=":n11_23_0" dir="l" state="m"/>
    <connection from=":n11_23" to="n11_n01" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n11_13" to="n11_n10" fromLane="0" toLane="1" via=":n11_24_0" dir="r" state="m"/>
    <connection from=":n11_24" to="n11_n10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_14" to="n11_n21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_14" to="n11_n21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_14" to="n11_n21" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n11_17" to="n11_n12" fromLane="0" toLane="2" via=":n11_25_0" dir="l" state="m"/>
    <connection from=":n11_25" to="n11_n12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n12_0" to="n12_n02" fromLane="0" toLane="1" via=":n12_18_0" dir="r" state="m"/>
    <connection from=":n12_18" to="n12_n02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_1" to="n12_n11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_1" to="n12_n11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_3" to="n12_bn" fromLane="0" toLane="3" via=":n12_19_0" dir="l" state="m"/>
    <connection from=":n12_19" to="n12_bn" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n12_4" to="n12_n13" fromLane="0" toLane="1" via=":n12_20_0" dir="r" state="m"/>
    <connection from=":n12_20" to="n12_n13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_5" to="n12_n02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_5" to="n12_n02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_5" to="n12_n02" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n12_8" to="n12_n11" fromLane="0" toLane="2" via=":n12_21_0" dir="l" state="m"/>
    <connection from=":n12_21" to="n12_n11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n12_9" to="n12_bn" fromLane="0" toLane="1" via=":n12_22_0" dir="r" state="m"/>
    <connection from=":n12_22" to="n12_bn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_10" to="n12_n13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_10" to="n12_n13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_12" to="n12_n02" fromLane="0" toLane="3" via=":n12_23_0" dir="l" state="m"/>
    <connection from=":n12_23" to="n12_n02" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n12_13" to="n12_n11" fromLane="0" toLane="1" via=":n12_24_0" dir="r" state="m"/>
    <connection from=":n12_24" to="n12_n11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_14" to="n12_bn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_14" to="n12_bn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_14" to="n12_bn" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n12_17" to="n12_n13" fromLane="0" toLane="2" via=":n12_25_0" dir="l" state="m"/>
    <connection from=":n12_25" to="n12_n13" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n13_0" to="n13_n03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_0" to="n13_n03" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n13_2" to="n13_n12" fromLane="0" toLane="2" via=":n13_8_0" dir="l" state="m"/>
    <connection from=":n13_8" to="n13_n12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n13_3" to="n13_n23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n13_4" to="n13_n03" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n13_5" to="n13_n12" fromLane="0" toLane="1" via=":n13_9_0" dir="r" state="m"/>
    <connection from=":n13_9" to="n13_n12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_6" to="n13_n23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_6" to="n13_n23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n20_0" to="n20_bs" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n20_1" to="n20_n30" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n20_2" to="n20_n21" fromLane="0" toLane="1" via=":n20_8_0" dir="r" state="m"/>
    <connection from=":n20_8" to="n20_n21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n20_3" to="n20_bs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_3" to="n20_bs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n20_5" to="n20_n30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_5" to="n20_n30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n20_7" to="n20_n21" fromLane="0" toLane="2" via=":n20_9_0" dir="l" state="m"/>
    <connection from=":n20_9" to="n20_n21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_0" to="n21_n11" fromLane="0" toLane="1" via=":n21_18_0" dir="r" state="m"/>
    <connection from=":n21_18" to="n21_n11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_1" to="n21_n20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_1" to="n21_n20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_3" to="n21_n31" fromLane="0" toLane="3" via=":n21_19_0" dir="l" state="m"/>
    <connection from=":n21_19" to="n21_n31" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n21_4" to="n21_n22" fromLane="0" toLane="1" via=":n21_20_0" dir="r" state="m"/>
    <connection from=":n21_20" to="n21_n22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_5" to="n21_n11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_5" to="n21_n11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_5" to="n21_n11" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n21_8" to="n21_n20" fromLane="0" toLane="2" via=":n21_21_0" dir="l" state="m"/>
    <connection from=":n21_21" to="n21_n20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_9" to="n21_n31" fromLane="0" toLane="1" via=":n21_22_0" dir="r" state="m"/>
    <connection from=":n21_22" to="n21_n31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_10" to="n21_n22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_10" to="n21_n22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_12" to="n21_n11" fromLane="0" toLane="3" via=":n21_23_0" dir="l" state="m"/>
    <connection from=":n21_23" to="n21_n11" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n21_13" to="n21_n20" fromLane="0" toLane="1" via=":n21_24_0" dir="r" state="m"/>
    <connection from=":n21_24" to="n21_n20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_14" to="n21_n31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_14" to="n21_n31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_14" to="n21_n31" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n21_17" to="n21_n22" fromLane="0" toLane="2" via=":n21_25_0" dir="l" state="m"/>
    <connection from=":n21_25" to="n21_n22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n22_0" to="n22_bn" fromLane="0" toLane="1" via=":n22_18_0" dir="r" state="m"/>
    <connection from=":n22_18" to="n22_bn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_1" to="n22_n21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_1" to="n22_n21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_3" to="n22_n32" fromLane="0" toLane="3" via=":n22_19_0" dir="l" state="m"/>
    <connection from=":n22_19" to="n22_n32" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n22_4" to="n22_n23" fromLane="0" toLane="1" via=":n22_20_0" dir="r" state="m"/>
    <connection from=":n22_20" to="n22_n23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_5" to="n22_bn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_5" to="n22_bn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_5" to="n22_bn" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n22_8" to="n22_n21" fromLane="0" toLane="2" via=":n22_21_0" dir="l" state="m"/>
    <connection from=":n22_21" to="n22_n21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n22_9" to="n22_n32" fromLane="0" toLane="1" via=":n22_22_0" dir="r" state="m"/>
    <connection from=":n22_22" to="n22_n32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_10" to="n22_n23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_10" to="n22_n23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_12" to="n22_bn" fromLane="0" toLane="3" via=":n22_23_0" dir="l" state="m"/>
    <connection from=":n22_23" to="n22_bn" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n22_13" to="n22_n21" fromLane="0" toLane="1" via=":n22_24_0" dir="r" state="m"/>
    <connection from=":n22_24" to="n22_n21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_14" to="n22_n32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_14" to="n22_n32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_14" to="n22_n32" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n22_17" to="n22_n23" fromLane="0" toLane="2" via=":n22_25_0" dir="l" state="m"/>
    <connection from=":n22_25" to="n22_n23" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n23_0" to="n23_n13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_0" to="n23_n13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n23_2" to="n23_n22" fromLane="0" toLane="2" via=":n23_8_0" dir="l" state="m"/>
    <connection from=":n23_8" to="n23_n22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n23_3" to="n23_n33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n23_4" to="n23_n13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n23_5" to="n23_n22" fromLane="0" toLane="1" via=":n23_9_0" dir="r" state="m"/>
    <connection from=":n23_9" to="n23_n22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_6" to="n23_n33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_6" to="n23_n33" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n30_0" to="n30_n20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n30_0" to="n30_n20" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n30_2" to="n30_n31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n30_2" to="n30_n31" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n31_0" to="n31_n21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n31_0" to="n31_n21" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n31_2" to="n31_n30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_2" to="n31_n30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n31_4" to="n31_n32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_4" to="n31_n32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n31_6" to="n31_n21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n31_6" to="n31_n21" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n31_8" to="n31_n30" fromLane="0" toLane="1" via=":n31_11_0" dir="r" state="m"/>
    <connection from=":n31_11" to="n31_n30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_8" to="n31_n30" fromLane="1" toLane="2" via=":n31_11_1" dir="r" state="m"/>
    <connection from=":n31_11" to="n31_n30" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n31_10" to="n31_n32" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n32_0" to="n32_n22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n32_0" to="n32_n22" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n32_2" to="n32_n31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_2" to="n32_n31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n32_4" to="n32_n33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_4" to="n32_n33" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n32_6" to="n32_n22" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n32_6" to="n32_n22" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n32_8" to="n32_n31" fromLane="0" toLane="1" via=":n32_11_0" dir="r" state="m"/>
    <connection from=":n32_11" to="n32_n31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_8" to="n32_n31" fromLane="1" toLane="2" via=":n32_11_1" dir="r" state="m"/>
    <connection from=":n32_11" to="n32_n31" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n32_10" to="n32_n33" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n33_0" to="n33_n23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n33_0" to="n33_n23" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n33_2" to="n33_n32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n33_2" to="n33_n32" fromLane="1" toLane="2" via=":n33_4_0" dir="r" state="m"/>
    <connection from=":n33_4" to="n33_n32" fromLane="0" toLane="2" dir="r" state="m"/>

    <connection from=":bn_c0" to=":bn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_c1" to=":bn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_c2" to=":bn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w0" to=":bn_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bn_w0" to="bn_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_bn" to=":bn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w1" to=":bn_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bn_w1" to="bn_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w2" to=":bn_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="n12_bn" to=":bn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_c0" to=":bs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_c1" to=":bs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_c2" to=":bs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_w0" to=":bs_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="n20_bs" to=":bs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_w1" to=":bs_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bs_w1" to="bs_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_bs" to=":bs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_w2" to=":bs_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bs_w2" to="bs_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00_c0" to=":n00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00_w0" to="n00_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n00" to=":n00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00_w1" to=":n00_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n00_w1" to="n00_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_n00" to=":n00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c0" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c1" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c2" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w0" to=":n01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w0" to="n01_n00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n01" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w1" to=":n01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w1" to="n01_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n01" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w2" to=":n01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w2" to="n01_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n00_n01" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c0" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c1" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c2" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w0" to=":n02_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w0" to="n02_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03_n02" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w1" to=":n02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w1" to="n02_n03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12_n02" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w2" to=":n02_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w2" to="n02_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n02" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_c0" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w0" to="n03_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n03" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w1" to=":n03_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n03_w1" to="n03_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n03" to=":n03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c0" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c1" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c2" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w0" to=":n10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w0" to="n10_n00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n10" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w1" to=":n10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w1" to="n10_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bs_n10" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w2" to=":n10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w2" to="n10_bs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n00_n10" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c0" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c1" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c2" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c3" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w0" to=":n11_c3" fromLane="0" toLane="0" tl="n11" linkIndex="21" dir="s" state="M"/>
    <connection from=":n11_w0" to="n11_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12_n11" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w1" to=":n11_c0" fromLane="0" toLane="0" tl="n11" linkIndex="18" dir="s" state="M"/>
    <connection from=":n11_w1" to="n11_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n11" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w2" to=":n11_c1" fromLane="0" toLane="0" tl="n11" linkIndex="19" dir="s" state="M"/>
    <connection from=":n11_w2" to="n11_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_n11" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w3" to=":n11_c2" fromLane="0" toLane="0" tl="n11" linkIndex="20" dir="s" state="M"/>
    <connection from=":n11_w3" to="n11_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n11" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c0" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c1" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c2" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c3" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w0" to=":n12_c3" fromLane="0" toLane="0" tl="n12" linkIndex="21" dir="s" state="M"/>
    <connection from=":n12_w0" to="n12_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n12" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w1" to=":n12_c0" fromLane="0" toLane="0" tl="n12" linkIndex="18" dir="s" state="M"/>
    <connection from=":n12_w1" to="n12_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bn_n12" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w2" to=":n12_c1" fromLane="0" toLane="0" tl="n12" linkIndex="19" dir="s" state="M"/>
    <connection from=":n12_w2" to="n12_bn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n12" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w3" to=":n12_c2" fromLane="0" toLane="0" tl="n12" linkIndex="20" dir="s" state="M"/>
    <connection from=":n12_w3" to="n12_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n12" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c0" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c1" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c2" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w0" to=":n13_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w0" to="n13_n03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n13" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w1" to=":n13_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w1" to="n13_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12_n13" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w2" to=":n13_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w2" to="n13_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03_n13" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c0" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c1" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c2" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w0" to=":n20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w0" to="n20_bs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n20" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w1" to=":n20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w1" to="n20_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30_n20" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w2" to=":n20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w2" to="n20_n30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bs_n20" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c0" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c1" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c2" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c3" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w0" to=":n21_c3" fromLane="0" toLane="0" tl="n21" linkIndex="21" dir="s" state="M"/>
    <connection from=":n21_w0" to="n21_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_n21" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w1" to=":n21_c0" fromLane="0" toLane="0" tl="n21" linkIndex="18" dir="s" state="M"/>
    <connection from=":n21_w1" to="n21_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n21" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w2" to=":n21_c1" fromLane="0" toLane="0" tl="n21" linkIndex="19" dir="s" state="M"/>
    <connection from=":n21_w2" to="n21_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20_n21" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w3" to=":n21_c2" fromLane="0" toLane="0" tl="n21" linkIndex="20" dir="s" state="M"/>
    <connection from=":n21_w3" to="n21_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n21" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c0" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c1" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c2" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c3" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w0" to=":n22_c3" fromLane="0" toLane="0" tl="n22" linkIndex="21" dir="s" state="M"/>
    <connection from=":n22_w0" to="n22_bn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n22" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w1" to=":n22_c0" fromLane="0" toLane="0" tl="n22" linkIndex="18" dir="s" state="M"/>
    <connection from=":n22_w1" to="n22_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n22" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w2" to=":n22_c1" fromLane="0" toLane="0" tl="n22" linkIndex="19" dir="s" state="M"/>
    <connection from=":n22_w2" to="n22_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n22" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w3" to=":n22_c2" fromLane="0" toLane="0" tl="n22" linkIndex="20" dir="s" state="M"/>
    <connection from=":n22_w3" to="n22_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bn_n22" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c0" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c1" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c2" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w0" to=":n23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w0" to="n23_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33_n23" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w1" to=":n23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w1" to="n23_n33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_n23" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w2" to=":n23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w2" to="n23_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n23" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_c0" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w0" to="n30_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n30" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w1" to=":n30_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n30_w1" to="n30_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20_n30" to=":n30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c0" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c1" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c2" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w0" to=":n31_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w0" to="n31_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n31" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w1" to=":n31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w1" to="n31_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30_n31" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w2" to=":n31_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w2" to="n31_n30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n31" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c0" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c1" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c2" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w0" to=":n32_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w0" to="n32_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33_n32" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w1" to=":n32_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w1" to="n32_n33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n32" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w2" to=":n32_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w2" to="n32_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_n32" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_c0" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w0" to="n33_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n33" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w1" to=":n33_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n33_w1" to="n33_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n33" to=":n33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
