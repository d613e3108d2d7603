<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="70.00,70.00,458.74,458.74" origBoundary="70.00,70.00,458.74,458.74" projParameter="!"/>

    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="11.11" length="37.63" width="3.50" shape="453.48,429.36 451.27,439.21 446.52,446.52 439.21,451.27 429.36,453.48"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="8.88" length="7.46" width="3.50" shape="453.48,429.36 451.18,436.46"/>
    </edge>
    <edge id=":d1_6" function="internal">
        <lane id=":d1_6_0" index="0" disallow="pedestrian" speed="8.88" length="19.64" width="3.50" shape="451.18,436.46 446.44,440.28 440.36,440.42 434.01,436.49"/>
    </edge>
    <edge id=":d1_2" function="internal">
        <lane id=":d1_2_0" index="0" disallow="pedestrian" speed="8.03" length="21.83" width="3.50" shape="436.49,434.01 441.86,438.23 445.90,438.82 448.61,435.76 449.99,429.07"/>
    </edge>
    <edge id=":d1_3" function="internal">
        <lane id=":d1_3_0" index="0" disallow="pedestrian" speed="8.88" length="27.10" width="3.50" shape="436.49,434.01 440.42,440.36 440.28,446.44 436.46,451.18 429.36,453.48"/>
    </edge>
    <edge id=":d1_4" function="internal">
        <lane id=":d1_4_0" index="0" disallow="pedestrian" speed="8.03" length="17.81" width="3.50" shape="429.07,449.99 435.76,448.61 438.82,445.90 438.23,441.86 436.50,439.66"/>
    </edge>
    <edge id=":d1_5" function="internal">
        <lane id=":d1_5_0" index="0" disallow="pedestrian" speed="11.11" length="28.60" width="3.50" shape="429.07,449.99 437.62,448.08 443.95,443.95 448.08,437.62 449.11,433.01"/>
    </edge>
    <edge id=":d1_7" function="internal">
        <lane id=":d1_7_0" index="0" disallow="pedestrian" speed="8.03" length="4.03" width="3.50" shape="436.50,439.66 434.01,436.49"/>
    </edge>
    <edge id=":d1_8" function="internal">
        <lane id=":d1_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="449.11,433.01 449.99,429.07"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_x1 x1_d1">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="448.08,430.92 455.05,431.50" outlineShape="448.24,428.92 455.22,429.50 454.54,433.46 444.98,432.66 445.97,432.16 447.54,430.68"/>
    </edge>
    <edge id=":d1_c1" function="crossing" crossingEdges="d1_five five_d1">
        <lane id=":d1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="434.19,439.14 439.14,434.19" outlineShape="432.71,437.80 437.80,432.71 439.40,433.67 441.56,433.78 442.64,433.52 433.52,442.64 432.78,437.73 431.36,439.14 428.76,446.25 428.92,448.24 430.68,447.54 432.16,445.97 433.24,443.86 433.52,442.64"/>
    </edge>
    <edge id=":d1_c2" function="crossing" crossingEdges="d1_y1 y1_d1">
        <lane id=":d1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="431.50,455.05 430.92,448.08" outlineShape="429.50,455.22 428.92,448.24 430.68,447.54 432.16,445.97 432.66,444.98 433.46,454.54"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.40" width="4.00" shape="429.50,455.22 429.67,457.21 437.50,455.86 444.03,453.21 449.27,449.27 453.21,444.03 455.86,437.50 457.21,429.67 455.22,429.50 453.96,436.81 451.48,442.91 447.80,447.80 442.91,451.48 436.81,453.96"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.13" width="4.00" shape="448.24,428.92 446.25,428.76 439.14,431.36 437.73,432.78 439.40,433.67 441.56,433.78 443.86,433.24 445.97,432.16 447.54,430.68"/>
    </edge>
    <edge id=":d1_w2" function="walkingarea">
        <lane id=":d1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.13" width="4.00" shape="432.78,437.73 431.36,439.14 428.76,446.25 428.92,448.24 430.68,447.54 432.16,445.97 433.24,443.86 433.78,441.56 433.67,439.40"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="324.75,218.00 323.95,212.42 321.56,208.44 317.58,206.05 316.00,205.82"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="324.75,218.00 324.75,182.00"/>
        <lane id=":e1_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="328.25,218.00 328.25,182.00"/>
    </edge>
    <edge id=":e1_9" function="internal">
        <lane id=":e1_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="316.00,205.82 312.00,205.25"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="335.25,182.00 335.25,218.00"/>
        <lane id=":e1_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="331.75,182.00 331.75,218.00"/>
    </edge>
    <edge id=":e1_5" function="internal">
        <lane id=":e1_5_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="331.75,182.00 330.89,188.01"/>
    </edge>
    <edge id=":e1_10" function="internal">
        <lane id=":e1_10_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="330.89,188.01 330.52,190.64 326.81,196.81 320.64,200.52 312.00,201.75"/>
    </edge>
    <edge id=":e1_6" function="internal">
        <lane id=":e1_6_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,194.75 317.58,193.95 321.56,191.56 323.95,187.58 324.18,186.00"/>
        <lane id=":e1_6_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="312.00,198.25 319.11,197.23 324.19,194.19 327.23,189.11 327.68,186.00"/>
    </edge>
    <edge id=":e1_8" function="internal">
        <lane id=":e1_8_0" index="0" disallow="pedestrian" speed="11.77" length="27.81" width="3.50" shape="312.00,198.25 320.64,199.48 326.81,203.19 330.52,209.36 331.18,214.00"/>
    </edge>
    <edge id=":e1_11" function="internal">
        <lane id=":e1_11_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,186.00 324.75,182.00"/>
        <lane id=":e1_11_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="327.68,186.00 328.25,182.00"/>
    </edge>
    <edge id=":e1_12" function="internal">
        <lane id=":e1_12_0" index="0" disallow="pedestrian" speed="11.77" length="4.04" width="3.50" shape="331.18,214.00 331.75,218.00"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_five five_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,216.00 323.00,216.00" outlineShape="337.00,218.00 323.00,218.00 322.69,214.64 322.48,214.00 337.00,214.00"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_se se_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,184.00 337.00,184.00" outlineShape="323.00,182.00 337.00,182.00 337.00,186.00 322.48,186.00 322.69,185.36"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="e1_rE rE_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="314.00,207.00 314.00,193.00" outlineShape="312.00,207.10 312.00,192.90 315.36,192.69 316.00,192.48 316.00,207.52 315.36,207.31"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="312.00,207.00 312.00,209.00 321.00,218.00 323.00,218.00 322.69,214.64 321.78,211.89 320.25,209.75 318.11,208.22 315.36,207.31"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="337.00,214.00 337.00,218.00 339.00,218.00 339.00,182.00 337.00,182.00 337.00,186.00"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,182.00 321.00,182.00 312.00,191.00 312.00,193.00 315.36,192.69 318.11,191.78 320.25,190.25 321.78,188.11 322.69,185.36"/>
    </edge>
    <edge id=":five_0" function="internal">
        <lane id=":five_0_0" index="0" disallow="pedestrian" speed="10.84" length="22.79" width="3.50" shape="328.25,352.28 327.23,344.83 324.19,339.51 319.11,336.31 316.00,335.85"/>
    </edge>
    <edge id=":five_1" function="internal">
        <lane id=":five_1_0" index="0" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="328.25,352.28 324.75,312.00"/>
        <lane id=":five_1_1" index="1" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="328.25,352.28 328.25,312.00"/>
    </edge>
    <edge id=":five_3" function="internal">
        <lane id=":five_3_0" index="0" disallow="pedestrian" speed="11.11" length="11.04" width="3.50" shape="328.25,352.28 329.75,341.77 329.97,341.41"/>
    </edge>
    <edge id=":five_4" function="internal">
        <lane id=":five_4_0" index="0" disallow="pedestrian" speed="8.67" length="5.23" width="3.50" shape="328.25,352.28 329.54,347.21"/>
    </edge>
    <edge id=":five_22" function="internal">
        <lane id=":five_22_0" index="0" disallow="pedestrian" speed="10.84" length="4.04" width="3.50" shape="316.00,335.85 312.00,335.25"/>
    </edge>
    <edge id=":five_23" function="internal">
        <lane id=":five_23_0" index="0" disallow="pedestrian" speed="11.11" length="27.72" width="3.50" shape="329.97,341.41 334.26,334.26 341.77,329.75 352.28,328.25"/>
    </edge>
    <edge id=":five_24" function="internal">
        <lane id=":five_24_0" index="0" disallow="pedestrian" speed="8.67" length="21.56" width="3.50" shape="329.54,347.21 330.06,345.19 334.63,341.18 340.70,340.78 346.99,344.52"/>
    </edge>
    <edge id=":five_5" function="internal">
        <lane id=":five_5_0" index="0" disallow="pedestrian" speed="7.97" length="18.33" width="3.50" shape="344.52,346.99 338.93,342.53 334.94,341.93 332.55,345.18 332.20,348.28"/>
    </edge>
    <edge id=":five_6" function="internal">
        <lane id=":five_6_0" index="0" disallow="pedestrian" speed="12.50" length="31.45" width="3.50" shape="344.52,346.99 338.08,341.85 330.52,338.19 321.82,335.98 316.00,335.55"/>
    </edge>
    <edge id=":five_7" function="internal">
        <lane id=":five_7_0" index="0" disallow="pedestrian" speed="12.50" length="35.56" width="3.50" shape="344.52,346.99 337.40,338.70 332.32,330.11 329.27,321.21 328.69,316.00"/>
    </edge>
    <edge id=":five_8" function="internal">
        <lane id=":five_8_0" index="0" disallow="pedestrian" speed="8.67" length="22.66" width="3.50" shape="344.52,346.99 340.78,340.70 341.18,334.63 345.19,330.06 348.28,329.27"/>
    </edge>
    <edge id=":five_25" function="internal">
        <lane id=":five_25_0" index="0" disallow="pedestrian" speed="7.97" length="4.03" width="3.50" shape="332.20,348.28 331.75,352.28"/>
    </edge>
    <edge id=":five_26" function="internal">
        <lane id=":five_26_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.50" shape="316.00,335.55 312.00,335.25"/>
    </edge>
    <edge id=":five_27" function="internal">
        <lane id=":five_27_0" index="0" disallow="pedestrian" speed="12.50" length="4.02" width="3.50" shape="328.69,316.00 328.25,312.00"/>
    </edge>
    <edge id=":five_28" function="internal">
        <lane id=":five_28_0" index="0" disallow="pedestrian" speed="8.67" length="4.13" width="3.50" shape="348.28,329.27 352.28,328.25"/>
    </edge>
    <edge id=":five_9" function="internal">
        <lane id=":five_9_0" index="0" disallow="pedestrian" speed="7.97" length="18.33" width="3.50" shape="352.28,331.75 345.18,332.55 341.93,334.94 342.53,338.93 344.48,341.37"/>
    </edge>
    <edge id=":five_10" function="internal">
        <lane id=":five_10_0" index="0" disallow="pedestrian" speed="11.11" length="29.07" width="3.50" shape="352.28,331.75 343.30,333.03 336.88,336.88 333.03,343.30 332.32,348.28"/>
    </edge>
    <edge id=":five_11" function="internal">
        <lane id=":five_11_0" index="0" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="352.28,331.75 312.00,335.25"/>
        <lane id=":five_11_1" index="1" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="352.28,331.75 312.00,331.75"/>
    </edge>
    <edge id=":five_13" function="internal">
        <lane id=":five_13_0" index="0" disallow="pedestrian" speed="12.39" length="11.87" width="3.50" shape="352.28,331.75 341.77,330.52 340.61,329.95"/>
    </edge>
    <edge id=":five_29" function="internal">
        <lane id=":five_29_0" index="0" disallow="pedestrian" speed="7.97" length="4.03" width="3.50" shape="344.48,341.37 346.99,344.52"/>
    </edge>
    <edge id=":five_30" function="internal">
        <lane id=":five_30_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="332.32,348.28 331.75,352.28"/>
    </edge>
    <edge id=":five_31" function="internal">
        <lane id=":five_31_0" index="0" disallow="pedestrian" speed="12.39" length="23.50" width="3.50" shape="340.61,329.95 334.26,326.81 329.75,320.64 328.25,312.00"/>
    </edge>
    <edge id=":five_14" function="internal">
        <lane id=":five_14_0" index="0" disallow="pedestrian" speed="10.84" length="22.80" width="3.50" shape="335.25,312.00 336.31,319.11 339.51,324.19 344.83,327.23 348.28,327.70"/>
    </edge>
    <edge id=":five_15" function="internal">
        <lane id=":five_15_0" index="0" disallow="pedestrian" speed="12.50" length="31.43" width="3.50" shape="335.25,312.00 335.98,321.82 338.19,330.52 341.85,338.08 344.48,341.37"/>
    </edge>
    <edge id=":five_16" function="internal">
        <lane id=":five_16_0" index="0" disallow="pedestrian" speed="12.50" length="40.43" width="3.50" shape="335.25,312.00 331.75,352.28"/>
    </edge>
    <edge id=":five_17" function="internal">
        <lane id=":five_17_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="331.75,312.00 330.89,318.01"/>
    </edge>
    <edge id=":five_32" function="internal">
        <lane id=":five_32_0" index="0" disallow="pedestrian" speed="10.84" length="4.04" width="3.50" shape="348.28,327.70 352.28,328.25"/>
    </edge>
    <edge id=":five_33" function="internal">
        <lane id=":five_33_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" width="3.50" shape="344.48,341.37 346.99,344.52"/>
    </edge>
    <edge id=":five_34" function="internal">
        <lane id=":five_34_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="330.89,318.01 330.52,320.64 326.81,326.81 320.64,330.52 312.00,331.75"/>
    </edge>
    <edge id=":five_18" function="internal">
        <lane id=":five_18_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,324.75 317.58,323.95 321.56,321.56 323.95,317.58 324.18,316.00"/>
    </edge>
    <edge id=":five_19" function="internal">
        <lane id=":five_19_0" index="0" disallow="pedestrian" speed="12.50" length="40.43" width="3.50" shape="312.00,324.75 352.28,328.25"/>
    </edge>
    <edge id=":five_20" function="internal">
        <lane id=":five_20_0" index="0" disallow="pedestrian" speed="12.50" length="7.80" width="3.50" shape="312.00,328.25 319.75,329.11"/>
    </edge>
    <edge id=":five_21" function="internal">
        <lane id=":five_21_0" index="0" disallow="pedestrian" speed="12.39" length="5.04" width="3.50" shape="312.00,328.25 316.97,329.11"/>
    </edge>
    <edge id=":five_35" function="internal">
        <lane id=":five_35_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,316.00 324.75,312.00"/>
    </edge>
    <edge id=":five_36" function="internal">
        <lane id=":five_36_0" index="0" disallow="pedestrian" speed="12.50" length="31.79" width="3.50" shape="319.75,329.11 321.21,329.27 330.11,332.32 338.70,337.40 346.99,344.52"/>
    </edge>
    <edge id=":five_37" function="internal">
        <lane id=":five_37_0" index="0" disallow="pedestrian" speed="12.39" length="30.33" width="3.50" shape="316.97,329.11 320.64,329.75 326.81,334.26 330.52,341.77 331.75,352.28"/>
    </edge>
    <edge id=":five_c0" function="crossing" crossingEdges="five_y1 y1_five">
        <lane id=":five_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="333.50,350.28 326.50,350.28" outlineShape="333.50,352.28 326.50,352.28 326.15,348.28 336.95,348.28 335.48,349.11 334.05,350.58"/>
    </edge>
    <edge id=":five_c1" function="crossing" crossingEdges="five_d1 d1_five">
        <lane id=":five_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="346.81,341.86 341.86,346.81" outlineShape="348.30,343.21 343.21,348.30 341.69,347.42 339.63,347.39 338.01,347.84 347.84,338.01 347.39,339.63 347.42,341.69"/>
    </edge>
    <edge id=":five_c2" function="crossing" crossingEdges="five_x1 x1_five">
        <lane id=":five_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="350.28,326.50 350.28,333.50" outlineShape="352.28,326.50 352.28,333.50 350.58,334.05 349.11,335.48 348.28,336.95 348.28,326.15"/>
    </edge>
    <edge id=":five_c3" function="crossing" crossingEdges="five_e1 e1_five">
        <lane id=":five_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,314.00 337.00,314.00" outlineShape="323.00,312.00 337.00,312.00 337.38,316.00 322.48,316.00 322.69,315.36"/>
    </edge>
    <edge id=":five_c4" function="crossing" crossingEdges="five_n1 n1_five">
        <lane id=":five_c4_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="314.00,337.00 314.00,323.00" outlineShape="312.00,337.00 312.00,323.00 315.36,322.69 316.00,322.48 316.00,337.38"/>
    </edge>
    <edge id=":five_w0" function="walkingarea">
        <lane id=":five_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.41" width="4.00" shape="312.00,337.00 312.00,339.00 324.50,352.28 326.50,352.28 326.10,347.61 324.89,343.79 322.88,340.82 320.06,338.70 316.43,337.42"/>
    </edge>
    <edge id=":five_w1" function="walkingarea">
        <lane id=":five_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="333.50,352.28 335.50,352.28 341.86,349.64 343.28,348.23 341.69,347.42 339.63,347.39 337.45,347.99 335.48,349.11 334.05,350.58"/>
    </edge>
    <edge id=":five_w2" function="walkingarea">
        <lane id=":five_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="348.23,343.28 349.64,341.86 352.28,335.50 352.28,333.50 350.58,334.05 349.11,335.48 347.99,337.45 347.39,339.63 347.42,341.69"/>
    </edge>
    <edge id=":five_w3" function="walkingarea">
        <lane id=":five_w3_0" index="0" allow="pedestrian" speed="2.78" length="13.41" width="4.00" shape="352.28,326.50 352.28,324.50 339.00,312.00 337.00,312.00 337.42,316.43 338.70,320.06 340.82,322.88 343.79,324.89 347.61,326.10"/>
    </edge>
    <edge id=":five_w4" function="walkingarea">
        <lane id=":five_w4_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,312.00 321.00,312.00 312.00,321.00 312.00,323.00 315.36,322.69 318.11,321.78 320.25,320.25 321.78,318.11 322.69,315.36"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="218.00,335.25 182.00,335.25"/>
        <lane id=":n1_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="218.00,331.75 182.00,331.75"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="218.00,331.75 209.36,330.52 203.19,326.81 199.48,320.64 198.25,312.00"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="205.25,312.00 206.05,317.58 208.44,321.56 212.42,323.95 214.00,324.18"/>
        <lane id=":n1_3_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="201.75,312.00 202.77,319.11 205.81,324.19 210.89,327.23 214.00,327.68"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="201.75,312.00 200.52,320.64 196.81,326.81 190.64,330.52 182.00,331.75"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="214.00,324.18 218.00,324.75"/>
        <lane id=":n1_10_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="214.00,327.68 218.00,328.25"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="182.00,324.75 187.58,323.95 191.56,321.56 193.95,317.58 194.75,312.00"/>
        <lane id=":n1_6_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="182.00,328.25 189.11,327.23 194.19,324.19 197.23,319.11 198.25,312.00"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="182.00,328.25 191.84,327.70 200.00,326.50 208.16,325.30 218.00,324.75"/>
        <lane id=":n1_8_1" index="1" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="182.00,328.25 218.00,328.25"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1_five five_n1">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="216.00,323.00 216.00,337.00" outlineShape="218.00,323.00 218.00,337.00 214.00,337.00 214.00,322.48 214.64,322.69"/>
    </edge>
    <edge id=":n1_c1" function="crossing" crossingEdges="n1_rN rN_n1">
        <lane id=":n1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="193.00,314.00 207.00,314.00" outlineShape="192.90,312.00 207.10,312.00 207.31,315.36 207.52,316.00 192.48,316.00 192.69,315.36"/>
    </edge>
    <edge id=":n1_c2" function="crossing" crossingEdges="n1_nw nw_n1">
        <lane id=":n1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="184.00,337.00 184.00,323.00" outlineShape="182.00,337.00 182.00,323.00 185.36,322.69 186.00,322.48 186.00,337.00"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="186.00,337.00 182.00,337.00 182.00,339.00 218.00,339.00 218.00,337.00 214.00,337.00"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="218.00,323.00 218.00,321.00 209.00,312.00 207.00,312.00 207.31,315.36 208.22,318.11 209.75,320.25 211.89,321.78 214.64,322.69"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="193.00,312.00 191.00,312.00 182.00,321.00 182.00,323.00 185.36,322.69 188.11,321.78 190.25,320.25 191.78,318.11 192.69,315.36"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.46" width="3.50" shape="71.45,330.52 70.81,329.99 70.39,329.61 70.01,329.19 69.48,328.55"/>
        <lane id=":nw_0_1" index="1" disallow="pedestrian" speed="13.89" length="2.46" width="3.50" shape="73.67,327.81 73.19,327.41 72.88,327.12 72.59,326.81 72.19,326.33"/>
    </edge>
    <edge id=":nw_2" function="internal">
        <lane id=":nw_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.08" width="3.50" shape="77.60,321.88 77.74,322.05 77.84,322.16 77.95,322.26 78.12,322.40"/>
        <lane id=":nw_2_1" index="1" disallow="pedestrian" speed="13.89" length="1.08" width="3.50" shape="74.89,324.10 75.16,324.43 75.36,324.64 75.57,324.84 75.90,325.11"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_n1 n1_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.68,319.78 68.80,330.60" outlineShape="79.23,321.05 70.34,331.87 66.58,330.92 67.06,331.51 67.42,331.93 67.74,332.26 68.07,332.58 68.49,332.94 69.08,333.42 70.28,331.95 67.25,329.34 76.13,318.51 79.89,320.00 78.95,320.77 79.04,320.89 79.11,320.96"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.35" width="4.00" shape="68.13,329.66 66.58,330.92 67.06,331.51 67.42,331.93 67.74,332.26 68.07,332.58 68.49,332.94 69.08,333.42 70.34,331.87 69.83,331.45 69.45,331.13 69.15,330.85 68.87,330.55 68.55,330.17"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="79.23,321.05 80.49,319.51 78.95,320.77 79.00,320.84 79.04,320.89 79.08,320.92 79.11,320.96 79.16,321.00"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" disallow="pedestrian" speed="10.42" length="21.06" width="3.50" shape="232.85,205.25 226.87,205.82 223.00,207.60 219.69,210.71 215.40,215.26"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" disallow="pedestrian" speed="10.42" length="16.50" width="3.50" shape="215.40,184.74 220.24,189.12 224.76,192.25 228.85,194.07"/>
        <lane id=":rE_1_1" index="1" disallow="pedestrian" speed="10.42" length="17.86" width="3.50" shape="215.40,184.74 221.55,190.65 226.51,194.87 228.85,196.44"/>
    </edge>
    <edge id=":rE_3" function="internal">
        <lane id=":rE_3_0" index="0" disallow="pedestrian" speed="6.94" length="34.80" width="3.50" shape="215.40,184.74 221.12,192.37 223.03,200.00 221.12,207.63 215.40,215.26"/>
    </edge>
    <edge id=":rE_4" function="internal">
        <lane id=":rE_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.06" width="3.50" shape="228.85,194.07 228.97,194.12 232.85,194.75"/>
        <lane id=":rE_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.43" width="3.50" shape="228.85,196.44 230.28,197.41 232.85,198.25"/>
    </edge>
    <edge id=":rE_c0" function="crossing" crossingEdges="rE_e1 e1_rE">
        <lane id=":rE_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="230.85,193.00 230.85,207.00" outlineShape="232.85,192.90 232.85,207.10 228.85,207.24 228.85,192.20 230.53,192.74"/>
    </edge>
    <edge id=":rE_w0" function="walkingarea">
        <lane id=":rE_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="217.36,215.77 218.78,217.18 232.85,209.00 232.85,207.00 228.85,207.24 225.95,207.99 223.71,209.26 221.70,211.08 219.49,213.48"/>
    </edge>
    <edge id=":rE_w1" function="walkingarea">
        <lane id=":rE_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="232.85,193.00 232.85,191.00 218.78,182.82 217.36,184.23 219.72,186.41 222.66,188.78 225.44,190.63 228.06,191.95 230.53,192.74"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" disallow="pedestrian" speed="10.42" length="20.56" width="3.50" shape="194.75,232.85 194.12,228.97 192.25,224.76 189.12,220.24 184.74,215.40"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" disallow="pedestrian" speed="10.42" length="16.50" width="3.50" shape="215.26,215.40 210.88,220.24 207.75,224.76 205.93,228.85"/>
        <lane id=":rN_1_1" index="1" disallow="pedestrian" speed="10.42" length="17.86" width="3.50" shape="215.26,215.40 209.35,221.55 205.13,226.51 203.56,228.85"/>
    </edge>
    <edge id=":rN_3" function="internal">
        <lane id=":rN_3_0" index="0" disallow="pedestrian" speed="6.94" length="34.80" width="3.50" shape="215.26,215.40 207.63,221.12 200.00,223.03 192.37,221.12 184.74,215.40"/>
    </edge>
    <edge id=":rN_4" function="internal">
        <lane id=":rN_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.06" width="3.50" shape="205.93,228.85 205.88,228.97 205.25,232.85"/>
        <lane id=":rN_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.43" width="3.50" shape="203.56,228.85 202.59,230.28 201.75,232.85"/>
    </edge>
    <edge id=":rN_c0" function="crossing" crossingEdges="rN_n1 n1_rN">
        <lane id=":rN_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="207.00,230.85 193.00,230.85" outlineShape="207.10,232.85 192.90,232.85 192.74,230.53 192.20,228.85 207.80,228.85 207.26,230.53"/>
    </edge>
    <edge id=":rN_w0" function="walkingarea">
        <lane id=":rN_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="184.23,217.36 182.82,218.78 191.00,232.85 193.00,232.85 192.74,230.53 191.95,228.06 190.63,225.44 188.78,222.66 186.41,219.72"/>
    </edge>
    <edge id=":rN_w1" function="walkingarea">
        <lane id=":rN_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="207.00,232.85 209.00,232.85 217.18,218.78 215.77,217.36 213.59,219.72 211.22,222.66 209.37,225.44 208.05,228.06 207.26,230.53"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" disallow="pedestrian" speed="10.42" length="20.56" width="3.50" shape="205.25,167.15 205.88,171.03 207.75,175.24 210.88,179.76 215.26,184.60"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" disallow="pedestrian" speed="10.42" length="16.50" width="3.50" shape="184.74,184.60 189.12,179.76 192.25,175.24 194.07,171.15"/>
        <lane id=":rS_1_1" index="1" disallow="pedestrian" speed="10.42" length="17.86" width="3.50" shape="184.74,184.60 190.65,178.45 194.87,173.49 196.44,171.15"/>
    </edge>
    <edge id=":rS_3" function="internal">
        <lane id=":rS_3_0" index="0" disallow="pedestrian" speed="6.94" length="34.80" width="3.50" shape="184.74,184.60 192.37,178.88 200.00,176.97 207.63,178.88 215.26,184.60"/>
    </edge>
    <edge id=":rS_4" function="internal">
        <lane id=":rS_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.06" width="3.50" shape="194.07,171.15 194.12,171.03 194.75,167.15"/>
        <lane id=":rS_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.43" width="3.50" shape="196.44,171.15 197.41,169.72 198.25,167.15"/>
    </edge>
    <edge id=":rS_c0" function="crossing" crossingEdges="rS_s1 s1_rS">
        <lane id=":rS_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="193.00,169.15 207.00,169.15" outlineShape="192.90,167.15 207.10,167.15 207.26,169.47 207.80,171.15 192.20,171.15 192.74,169.47"/>
    </edge>
    <edge id=":rS_w0" function="walkingarea">
        <lane id=":rS_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="215.77,182.64 217.18,181.22 209.00,167.15 207.00,167.15 207.26,169.47 208.05,171.94 209.37,174.56 211.22,177.34 213.59,180.28"/>
    </edge>
    <edge id=":rS_w1" function="walkingarea">
        <lane id=":rS_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="193.00,167.15 191.00,167.15 182.82,181.22 184.23,182.64 186.41,180.28 188.78,177.34 190.63,174.56 191.95,171.94 192.74,169.47"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" disallow="pedestrian" speed="10.42" length="16.50" width="3.50" shape="184.60,215.26 179.76,210.88 175.24,207.75 171.15,205.93"/>
        <lane id=":rW_0_1" index="1" disallow="pedestrian" speed="10.42" length="17.86" width="3.50" shape="184.60,215.26 178.45,209.35 173.49,205.13 171.15,203.56"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" disallow="pedestrian" speed="6.94" length="34.80" width="3.50" shape="184.60,215.26 178.88,207.63 176.97,200.00 178.88,192.37 184.60,184.74"/>
    </edge>
    <edge id=":rW_4" function="internal">
        <lane id=":rW_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.06" width="3.50" shape="171.15,205.93 171.03,205.88 167.15,205.25"/>
        <lane id=":rW_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.43" width="3.50" shape="171.15,203.56 169.72,202.59 167.15,201.75"/>
    </edge>
    <edge id=":rW_3" function="internal">
        <lane id=":rW_3_0" index="0" disallow="pedestrian" speed="10.42" length="20.56" width="3.50" shape="167.15,194.75 171.03,194.12 175.24,192.25 179.76,189.12 184.60,184.74"/>
    </edge>
    <edge id=":rW_c0" function="crossing" crossingEdges="rW_w1 w1_rW">
        <lane id=":rW_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="169.15,207.00 169.15,193.00" outlineShape="167.15,207.10 167.15,192.90 169.47,192.74 171.15,192.20 171.15,207.80 169.47,207.26"/>
    </edge>
    <edge id=":rW_w0" function="walkingarea">
        <lane id=":rW_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="167.15,207.00 167.15,209.00 181.22,217.18 182.64,215.77 180.28,213.59 177.34,211.22 174.56,209.37 171.94,208.05 169.47,207.26"/>
    </edge>
    <edge id=":rW_w1" function="walkingarea">
        <lane id=":rW_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.73" width="4.00" shape="182.64,184.23 181.22,182.82 167.15,191.00 167.15,193.00 169.47,192.74 171.94,191.95 174.56,190.63 177.34,188.78 180.28,186.41"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="194.75,88.00 193.95,82.42 191.56,78.44 187.58,76.05 186.00,75.82"/>
        <lane id=":s1_0_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="198.25,88.00 197.23,80.89 194.19,75.81 189.11,72.77 186.00,72.32"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="198.25,88.00 199.48,79.36 203.19,73.19 209.36,69.48 218.00,68.25"/>
    </edge>
    <edge id=":s1_10" function="internal">
        <lane id=":s1_10_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="186.00,75.82 182.00,75.25"/>
        <lane id=":s1_10_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="186.00,72.32 182.00,71.75"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="218.00,75.25 212.42,76.05 208.44,78.44 206.05,82.42 205.25,88.00"/>
        <lane id=":s1_3_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="218.00,71.75 210.89,72.77 205.81,75.81 202.77,80.89 201.75,88.00"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="218.00,71.75 208.16,72.30 200.00,73.50 191.84,74.70 182.00,75.25"/>
        <lane id=":s1_5_1" index="1" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="218.00,71.75 182.00,71.75"/>
    </edge>
    <edge id=":s1_7" function="internal">
        <lane id=":s1_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="182.00,64.75 218.00,64.75"/>
        <lane id=":s1_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="182.00,68.25 218.00,68.25"/>
    </edge>
    <edge id=":s1_9" function="internal">
        <lane id=":s1_9_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="182.00,68.25 190.64,69.48 196.81,73.19 200.52,79.36 201.75,88.00"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1_rS rS_s1">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="207.00,86.00 193.00,86.00" outlineShape="207.10,88.00 192.90,88.00 192.69,84.64 192.48,84.00 207.52,84.00 207.31,84.64"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1_se se_s1">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="216.00,63.00 216.00,77.00" outlineShape="218.00,63.00 218.00,77.10 214.64,77.31 214.00,77.52 214.00,63.00"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="s1_sw sw_s1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="184.00,77.00 184.00,63.00" outlineShape="182.00,77.10 182.00,63.00 186.00,63.00 186.00,77.52 185.36,77.31"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="182.00,77.00 182.00,79.00 191.00,88.00 193.00,88.00 192.69,84.64 191.78,81.89 190.25,79.75 188.11,78.22 185.36,77.31"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="207.00,88.00 209.00,88.00 218.00,79.00 218.00,77.00 214.64,77.31 211.89,78.22 209.75,79.75 208.22,81.89 207.31,84.64"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="214.00,63.00 218.00,63.00 218.00,61.00 182.00,61.00 182.00,63.00 186.00,63.00"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="13.89" length="1.08" width="3.50" shape="322.40,78.12 322.26,77.95 322.16,77.84 322.05,77.74 321.88,77.60"/>
        <lane id=":se_0_1" index="1" disallow="pedestrian" speed="13.89" length="1.08" width="3.50" shape="325.11,75.90 324.84,75.57 324.64,75.36 324.43,75.16 324.10,74.89"/>
    </edge>
    <edge id=":se_2" function="internal">
        <lane id=":se_2_0" index="0" disallow="pedestrian" speed="13.89" length="2.46" width="3.50" shape="328.55,69.48 329.19,70.01 329.61,70.39 329.99,70.81 330.52,71.45"/>
        <lane id=":se_2_1" index="1" disallow="pedestrian" speed="13.89" length="2.46" width="3.50" shape="326.33,72.19 326.81,72.59 327.12,72.88 327.41,73.19 327.81,73.67"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e1 e1_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="330.60,68.80 319.78,77.68" outlineShape="331.95,70.28 321.05,79.23 320.00,79.89 319.51,80.49 321.05,79.23 318.51,76.13 329.34,67.25 330.92,66.58 329.66,68.13 330.17,68.55 330.55,68.87 330.85,69.15 331.13,69.45 331.45,69.83"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="320.77,78.95 319.51,80.49 321.05,79.23 321.00,79.16 320.96,79.11 320.92,79.08 320.89,79.04 320.84,79.00"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.35" width="4.00" shape="331.87,70.34 333.42,69.08 332.94,68.49 332.58,68.07 332.26,67.74 331.93,67.42 331.51,67.06 330.92,66.58 329.66,68.13 330.17,68.55 330.55,68.87 330.85,69.15 331.13,69.45 331.45,69.83"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="13.89" length="1.08" width="3.50" shape="78.12,77.60 77.95,77.74 77.84,77.84 77.74,77.95 77.60,78.12"/>
        <lane id=":sw_0_1" index="1" disallow="pedestrian" speed="13.89" length="1.08" width="3.50" shape="75.90,74.89 75.57,75.16 75.36,75.36 75.16,75.57 74.89,75.90"/>
    </edge>
    <edge id=":sw_2" function="internal">
        <lane id=":sw_2_0" index="0" disallow="pedestrian" speed="13.89" length="2.46" width="3.50" shape="69.48,71.45 70.01,70.81 70.39,70.39 70.81,70.01 71.45,69.48"/>
        <lane id=":sw_2_1" index="1" disallow="pedestrian" speed="13.89" length="2.46" width="3.50" shape="72.19,73.67 72.59,73.19 72.88,72.88 73.19,72.59 73.67,72.19"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_s1 s1_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="68.80,69.40 77.68,80.22" outlineShape="70.28,68.05 79.23,78.95 79.89,80.00 80.49,80.49 79.23,78.95 76.13,81.49 67.25,70.66 66.58,69.08 68.13,70.34 68.55,69.83 68.87,69.45 69.15,69.15 69.45,68.87 69.83,68.55"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="78.95,79.23 80.49,80.49 79.23,78.95 79.16,79.00 79.11,79.04 79.08,79.08 79.04,79.11 79.00,79.16"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.35" width="4.00" shape="70.34,68.13 69.08,66.58 68.49,67.06 68.07,67.42 67.74,67.74 67.42,68.07 67.06,68.49 66.58,69.08 68.13,70.34 68.55,69.83 68.87,69.45 69.15,69.15 69.45,68.87 69.83,68.55"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="64.75,218.00 64.75,182.00"/>
        <lane id=":w1_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="68.25,218.00 68.25,182.00"/>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="68.25,218.00 69.11,211.99"/>
    </edge>
    <edge id=":w1_9" function="internal">
        <lane id=":w1_9_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="69.11,211.99 69.48,209.36 73.19,203.19 79.36,199.48 88.00,198.25"/>
    </edge>
    <edge id=":w1_3" function="internal">
        <lane id=":w1_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="88.00,205.25 82.42,206.05 78.44,208.44 76.05,212.42 75.82,214.00"/>
        <lane id=":w1_3_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="88.00,201.75 80.89,202.77 75.81,205.81 72.77,210.89 72.32,214.00"/>
    </edge>
    <edge id=":w1_5" function="internal">
        <lane id=":w1_5_0" index="0" disallow="pedestrian" speed="11.77" length="27.81" width="3.50" shape="88.00,201.75 79.36,200.52 73.19,196.81 69.48,190.64 68.82,186.00"/>
    </edge>
    <edge id=":w1_10" function="internal">
        <lane id=":w1_10_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="75.82,214.00 75.25,218.00"/>
        <lane id=":w1_10_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="72.32,214.00 71.75,218.00"/>
    </edge>
    <edge id=":w1_11" function="internal">
        <lane id=":w1_11_0" index="0" disallow="pedestrian" speed="11.77" length="4.04" width="3.50" shape="68.82,186.00 68.25,182.00"/>
    </edge>
    <edge id=":w1_6" function="internal">
        <lane id=":w1_6_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="75.25,182.00 76.05,187.58 78.44,191.56 82.42,193.95 84.00,194.18"/>
    </edge>
    <edge id=":w1_7" function="internal">
        <lane id=":w1_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="75.25,182.00 75.25,218.00"/>
        <lane id=":w1_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="71.75,182.00 71.75,218.00"/>
    </edge>
    <edge id=":w1_12" function="internal">
        <lane id=":w1_12_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="84.00,194.18 88.00,194.75"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w1_nw nw_w1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.00,216.00 63.00,216.00" outlineShape="77.10,218.00 63.00,218.00 63.00,214.00 77.52,214.00 77.31,214.64"/>
    </edge>
    <edge id=":w1_c1" function="crossing" crossingEdges="w1_rW rW_w1">
        <lane id=":w1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="86.00,193.00 86.00,207.00" outlineShape="88.00,192.90 88.00,207.10 84.64,207.31 84.00,207.52 84.00,192.48 84.64,192.69"/>
    </edge>
    <edge id=":w1_c2" function="crossing" crossingEdges="w1_sw sw_w1">
        <lane id=":w1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="63.00,184.00 77.00,184.00" outlineShape="63.00,182.00 77.10,182.00 77.31,185.36 77.52,186.00 63.00,186.00"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="63.00,186.00 63.00,182.00 61.00,182.00 61.00,218.00 63.00,218.00 63.00,214.00"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="77.00,218.00 79.00,218.00 88.00,209.00 88.00,207.00 84.64,207.31 81.89,208.22 79.75,209.75 78.22,211.89 77.31,214.64"/>
    </edge>
    <edge id=":w1_w2" function="walkingarea">
        <lane id=":w1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="88.00,193.00 88.00,191.00 79.00,182.00 77.00,182.00 77.31,185.36 78.22,188.11 79.75,190.25 81.89,191.78 84.64,192.69"/>
    </edge>
    <edge id=":x1_0" function="internal">
        <lane id=":x1_0_0" index="0" disallow="pedestrian" speed="11.11" length="0.79" width="3.50" shape="454.03,336.03 453.89,335.84 453.79,335.72 453.67,335.61 453.50,335.45"/>
    </edge>
    <edge id=":x1_1" function="internal">
        <lane id=":x1_1_0" index="0" disallow="pedestrian" speed="11.11" length="1.53" width="3.50" shape="455.81,332.82 456.15,333.12 456.37,333.34 456.57,333.58 456.84,333.95"/>
    </edge>
    <edge id=":x1_c0" function="crossing" crossingEdges="x1_d1 d1_x1">
        <lane id=":x1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="457.06,331.30 451.43,335.47" outlineShape="458.25,332.90 452.63,337.07 451.57,337.63 451.02,338.26 452.55,337.13 450.24,333.86 455.87,329.69 458.29,330.01 456.97,331.51 457.27,331.78 457.49,331.98 457.66,332.15 457.82,332.34 458.01,332.58"/>
    </edge>
    <edge id=":x1_w0" function="walkingarea">
        <lane id=":x1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="452.34,336.76 451.02,338.26 452.63,337.07 452.57,337.00 452.53,336.95 452.50,336.91 452.46,336.87 452.41,336.82"/>
    </edge>
    <edge id=":x1_w1" function="walkingarea">
        <lane id=":x1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.71" width="4.00" shape="458.25,332.90 459.86,331.71 459.56,331.32 459.34,331.03 459.14,330.80 458.93,330.58 458.66,330.33 458.29,330.01 456.97,331.51 457.27,331.78 457.49,331.98 457.66,332.15 457.82,332.34 458.01,332.58"/>
    </edge>
    <edge id=":y1_0" function="internal">
        <lane id=":y1_0_0" index="0" disallow="pedestrian" speed="11.11" length="1.53" width="3.50" shape="333.95,456.84 333.58,456.57 333.34,456.37 333.12,456.15 332.82,455.81"/>
    </edge>
    <edge id=":y1_1" function="internal">
        <lane id=":y1_1_0" index="0" disallow="pedestrian" speed="11.11" length="0.79" width="3.50" shape="335.45,453.50 335.61,453.67 335.72,453.79 335.84,453.89 336.03,454.03"/>
    </edge>
    <edge id=":y1_c0" function="crossing" crossingEdges="y1_d1 d1_y1">
        <lane id=":y1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="335.47,451.43 331.30,457.06" outlineShape="337.13,452.55 332.84,458.33 330.01,458.29 330.33,458.66 330.58,458.93 330.80,459.14 331.03,459.34 331.32,459.56 331.71,459.86 332.90,458.25 329.69,455.87 333.86,450.24 337.63,451.57 336.76,452.34 336.87,452.46 336.95,452.53"/>
    </edge>
    <edge id=":y1_w0" function="walkingarea">
        <lane id=":y1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.71" width="4.00" shape="331.51,456.97 330.01,458.29 330.33,458.66 330.58,458.93 330.80,459.14 331.03,459.34 331.32,459.56 331.71,459.86 332.90,458.25 332.58,458.01 332.34,457.82 332.15,457.66 331.98,457.49 331.78,457.27"/>
    </edge>
    <edge id=":y1_w1" function="walkingarea">
        <lane id=":y1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="337.07,452.63 338.26,451.02 336.76,452.34 336.82,452.41 336.87,452.46 336.91,452.50 336.95,452.53 337.00,452.57"/>
    </edge>

    <edge id="d1_five" from="d1" to="five" priority="1">
        <lane id="d1_five_0" index="0" allow="pedestrian" speed="11.11" length="126.57" width="2.00" shape="432.07,438.43 342.57,348.94"/>
        <lane id="d1_five_1" index="1" disallow="pedestrian" speed="11.11" length="126.57" width="3.50" shape="434.01,436.49 344.52,346.99"/>
    </edge>
    <edge id="d1_x1" from="d1" to="x1" priority="1" shape="450.00,450.00 458.74,345.16 458.68,342.27 458.03,339.46 456.81,336.84 455.09,334.52">
        <lane id="d1_x1_0" index="0" allow="pedestrian" speed="11.11" length="93.06" width="2.00" shape="447.25,428.84 454.24,345.02 454.19,342.83 453.75,340.93 452.92,339.15 451.82,337.67"/>
        <lane id="d1_x1_1" index="1" disallow="pedestrian" speed="11.11" length="93.06" width="3.50" shape="449.99,429.07 456.99,345.11 456.93,342.49 456.37,340.03 455.30,337.74 454.03,336.03"/>
    </edge>
    <edge id="d1_y1" from="d1" to="y1" priority="1" shape="450.00,450.00 345.16,458.74 342.27,458.68 339.46,458.03 336.84,456.81 334.52,455.09">
        <lane id="d1_y1_0" index="0" allow="pedestrian" speed="11.11" length="97.58" width="2.00" shape="429.59,456.22 345.30,463.24 341.71,463.17 337.99,462.31 334.53,460.70 332.31,459.05"/>
        <lane id="d1_y1_1" index="1" disallow="pedestrian" speed="11.11" length="97.58" width="3.50" shape="429.36,453.48 345.21,460.49 342.05,460.43 338.89,459.69 335.94,458.32 333.95,456.84"/>
    </edge>
    <edge id="e1_five" from="e1" to="five" priority="2">
        <lane id="e1_five_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="338.00,218.00 338.00,312.00"/>
        <lane id="e1_five_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="335.25,218.00 335.25,312.00"/>
        <lane id="e1_five_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="331.75,218.00 331.75,312.00"/>
    </edge>
    <edge id="e1_rE" from="e1" to="rE" priority="3">
        <lane id="e1_rE_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="312.00,208.00 232.85,208.00"/>
        <lane id="e1_rE_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="312.00,205.25 232.85,205.25"/>
        <lane id="e1_rE_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="312.00,201.75 232.85,201.75"/>
    </edge>
    <edge id="e1_se" from="e1" to="se" priority="2" shape="330.00,200.00 330.00,84.00 329.73,81.27 328.93,78.64 327.64,76.22 325.90,74.10">
        <lane id="e1_se_0" index="0" allow="pedestrian" speed="13.89" length="104.65" width="2.00" shape="322.00,182.00 322.00,84.39 321.85,82.84 321.50,81.71 320.95,80.68 320.28,79.86"/>
        <lane id="e1_se_1" index="1" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="324.75,182.00 324.75,84.26 324.56,82.30 324.06,80.66 323.25,79.15 322.40,78.12"/>
        <lane id="e1_se_2" index="2" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="328.25,182.00 328.25,84.09 328.01,81.61 327.31,79.31 326.18,77.20 325.11,75.90"/>
    </edge>
    <edge id="five_d1" from="five" to="d1" priority="1">
        <lane id="five_d1_0" index="0" allow="pedestrian" speed="11.11" length="126.57" width="2.00" shape="348.94,342.57 438.43,432.07"/>
        <lane id="five_d1_1" index="1" disallow="pedestrian" speed="11.11" length="126.57" width="3.50" shape="346.99,344.52 436.49,434.01"/>
    </edge>
    <edge id="five_e1" from="five" to="e1" priority="2">
        <lane id="five_e1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="322.00,312.00 322.00,218.00"/>
        <lane id="five_e1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="324.75,312.00 324.75,218.00"/>
        <lane id="five_e1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="328.25,312.00 328.25,218.00"/>
    </edge>
    <edge id="five_n1" from="five" to="n1" priority="2">
        <lane id="five_n1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="312.00,338.00 218.00,338.00"/>
        <lane id="five_n1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="312.00,335.25 218.00,335.25"/>
        <lane id="five_n1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="312.00,331.75 218.00,331.75"/>
    </edge>
    <edge id="five_x1" from="five" to="x1" priority="1" shape="330.00,330.00 444.78,330.00 447.66,330.30 450.41,331.18 452.92,332.61 455.09,334.52">
        <lane id="five_x1_0" index="0" allow="pedestrian" speed="11.11" length="105.74" width="2.00" shape="352.28,325.50 445.01,325.50 448.59,325.87 452.23,327.04 455.55,328.93 457.63,330.76"/>
        <lane id="five_x1_1" index="1" disallow="pedestrian" speed="11.11" length="105.74" width="3.50" shape="352.28,328.25 444.87,328.25 448.02,328.58 451.12,329.57 453.94,331.18 455.81,332.82"/>
    </edge>
    <edge id="five_y1" from="five" to="y1" priority="1" shape="330.00,330.00 330.00,444.78 330.30,447.66 331.18,450.41 332.61,452.92 334.52,455.09">
        <lane id="five_y1_0" index="0" allow="pedestrian" speed="11.11" length="101.22" width="2.00" shape="334.50,352.28 334.50,444.55 334.73,446.73 335.32,448.59 336.29,450.29 337.51,451.68"/>
        <lane id="five_y1_1" index="1" disallow="pedestrian" speed="11.11" length="101.22" width="3.50" shape="331.75,352.28 331.75,444.69 332.02,447.30 332.79,449.70 334.04,451.90 335.45,453.50"/>
    </edge>
    <edge id="n1_five" from="n1" to="five" priority="2">
        <lane id="n1_five_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="218.00,322.00 312.00,322.00"/>
        <lane id="n1_five_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="218.00,324.75 312.00,324.75"/>
        <lane id="n1_five_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="218.00,328.25 312.00,328.25"/>
    </edge>
    <edge id="n1_nw" from="n1" to="nw" priority="2" shape="200.00,330.00 84.00,330.00 81.27,329.73 78.64,328.93 76.22,327.64 74.10,325.90">
        <lane id="n1_nw_0" index="0" allow="pedestrian" speed="13.89" length="111.54" width="2.00" shape="182.00,338.00 83.61,338.00 79.70,337.61 75.57,336.36 71.76,334.33 69.71,332.65"/>
        <lane id="n1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="182.00,335.25 83.74,335.25 80.24,334.90 76.62,333.80 73.29,332.03 71.45,330.52"/>
        <lane id="n1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="182.00,331.75 83.91,331.75 80.93,331.45 77.97,330.55 75.24,329.10 73.67,327.81"/>
    </edge>
    <edge id="n1_rN" from="n1" to="rN" priority="3">
        <lane id="n1_rN_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="192.00,312.00 192.00,232.85"/>
        <lane id="n1_rN_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="194.75,312.00 194.75,232.85"/>
        <lane id="n1_rN_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="198.25,312.00 198.25,232.85"/>
    </edge>
    <edge id="nw_n1" from="nw" to="n1" priority="2" shape="74.10,325.90 76.22,327.64 78.64,328.93 81.27,329.73 84.00,330.00 200.00,330.00">
        <lane id="nw_n1_0" index="0" allow="pedestrian" speed="13.89" length="104.65" width="2.00" shape="79.86,320.28 80.68,320.95 81.71,321.50 82.84,321.85 84.39,322.00 182.00,322.00"/>
        <lane id="nw_n1_1" index="1" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="78.12,322.40 79.15,323.25 80.66,324.06 82.30,324.56 84.26,324.75 182.00,324.75"/>
        <lane id="nw_n1_2" index="2" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="75.90,325.11 77.20,326.18 79.31,327.31 81.61,328.01 84.09,328.25 182.00,328.25"/>
    </edge>
    <edge id="nw_w1" from="nw" to="w1" priority="2" shape="74.10,325.90 72.36,323.78 71.07,321.36 70.27,318.73 70.00,316.00 70.00,200.00">
        <lane id="nw_w1_0" index="0" allow="pedestrian" speed="13.89" length="111.54" width="2.00" shape="67.35,330.29 65.67,328.24 63.64,324.43 62.39,320.30 62.00,316.39 62.00,218.00"/>
        <lane id="nw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="69.48,328.55 67.97,326.71 66.20,323.38 65.10,319.76 64.75,316.26 64.75,218.00"/>
        <lane id="nw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="72.19,326.33 70.90,324.76 69.45,322.03 68.55,319.07 68.25,316.09 68.25,218.00"/>
    </edge>
    <edge id="rE_e1" from="rE" to="e1" priority="3">
        <lane id="rE_e1_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="232.85,192.00 312.00,192.00"/>
        <lane id="rE_e1_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="232.85,194.75 312.00,194.75"/>
        <lane id="rE_e1_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="232.85,198.25 312.00,198.25"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="3" shape="220.00,200.00 219.70,203.47 218.79,206.84 217.32,210.00 215.32,212.86 212.86,215.32 210.00,217.32 206.84,218.79 203.47,219.70 200.00,220.00">
        <lane id="rE_rN_0" index="0" allow="pedestrian" speed="6.94" length="1.23" width="2.00" shape="218.07,216.48 216.48,218.07"/>
        <lane id="rE_rN_1" index="1" disallow="pedestrian" speed="6.94" length="1.23" width="3.50" shape="215.40,215.26 215.26,215.40"/>
    </edge>
    <edge id="rN_n1" from="rN" to="n1" priority="3">
        <lane id="rN_n1_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="208.00,232.85 208.00,312.00"/>
        <lane id="rN_n1_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="205.25,232.85 205.25,312.00"/>
        <lane id="rN_n1_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="201.75,232.85 201.75,312.00"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="3" shape="200.00,220.00 196.53,219.70 193.16,218.79 190.00,217.32 187.14,215.32 184.68,212.86 182.68,210.00 181.21,206.84 180.30,203.47 180.00,200.00">
        <lane id="rN_rW_0" index="0" allow="pedestrian" speed="6.94" length="1.23" width="2.00" shape="183.52,218.07 181.93,216.48"/>
        <lane id="rN_rW_1" index="1" disallow="pedestrian" speed="6.94" length="1.23" width="3.50" shape="184.74,215.40 184.60,215.26"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="3" shape="200.00,180.00 203.47,180.30 206.84,181.21 210.00,182.68 212.86,184.68 215.32,187.14 217.32,190.00 218.79,193.16 219.70,196.53 220.00,200.00">
        <lane id="rS_rE_0" index="0" allow="pedestrian" speed="6.94" length="1.23" width="2.00" shape="216.48,181.93 218.07,183.52"/>
        <lane id="rS_rE_1" index="1" disallow="pedestrian" speed="6.94" length="1.23" width="3.50" shape="215.26,184.60 215.40,184.74"/>
    </edge>
    <edge id="rS_s1" from="rS" to="s1" priority="3">
        <lane id="rS_s1_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="192.00,167.15 192.00,88.00"/>
        <lane id="rS_s1_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="194.75,167.15 194.75,88.00"/>
        <lane id="rS_s1_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="198.25,167.15 198.25,88.00"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="3" shape="180.00,200.00 180.30,196.53 181.21,193.16 182.68,190.00 184.68,187.14 187.14,184.68 190.00,182.68 193.16,181.21 196.53,180.30 200.00,180.00">
        <lane id="rW_rS_0" index="0" allow="pedestrian" speed="6.94" length="1.23" width="2.00" shape="181.93,183.52 183.52,181.93"/>
        <lane id="rW_rS_1" index="1" disallow="pedestrian" speed="6.94" length="1.23" width="3.50" shape="184.60,184.74 184.74,184.60"/>
    </edge>
    <edge id="rW_w1" from="rW" to="w1" priority="3">
        <lane id="rW_w1_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="167.15,208.00 88.00,208.00"/>
        <lane id="rW_w1_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="167.15,205.25 88.00,205.25"/>
        <lane id="rW_w1_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="167.15,201.75 88.00,201.75"/>
    </edge>
    <edge id="s1_rS" from="s1" to="rS" priority="3">
        <lane id="s1_rS_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="208.00,88.00 208.00,167.15"/>
        <lane id="s1_rS_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="205.25,88.00 205.25,167.15"/>
        <lane id="s1_rS_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="201.75,88.00 201.75,167.15"/>
    </edge>
    <edge id="s1_se" from="s1" to="se" priority="2" shape="200.00,70.00 316.00,70.00 318.73,70.27 321.36,71.07 323.78,72.36 325.90,74.10">
        <lane id="s1_se_0" index="0" allow="pedestrian" speed="13.89" length="111.54" width="2.00" shape="218.00,62.00 316.39,62.00 320.30,62.39 324.43,63.64 328.24,65.67 330.29,67.35"/>
        <lane id="s1_se_1" index="1" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="218.00,64.75 316.26,64.75 319.76,65.10 323.38,66.20 326.71,67.97 328.55,69.48"/>
        <lane id="s1_se_2" index="2" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="218.00,68.25 316.09,68.25 319.07,68.55 322.03,69.45 324.76,70.90 326.33,72.19"/>
    </edge>
    <edge id="s1_sw" from="s1" to="sw" priority="2" shape="200.00,70.00 84.00,70.00 81.27,70.27 78.64,71.07 76.22,72.36 74.10,74.10">
        <lane id="s1_sw_0" index="0" allow="pedestrian" speed="13.89" length="104.65" width="2.00" shape="182.00,78.00 84.39,78.00 82.84,78.15 81.71,78.50 80.68,79.05 79.86,79.72"/>
        <lane id="s1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="182.00,75.25 84.26,75.25 82.30,75.44 80.66,75.94 79.15,76.75 78.12,77.60"/>
        <lane id="s1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="182.00,71.75 84.09,71.75 81.61,71.99 79.31,72.69 77.20,73.82 75.90,74.89"/>
    </edge>
    <edge id="se_e1" from="se" to="e1" priority="2" shape="325.90,74.10 327.64,76.22 328.93,78.64 329.73,81.27 330.00,84.00 330.00,200.00">
        <lane id="se_e1_0" index="0" allow="pedestrian" speed="13.89" length="111.54" width="2.00" shape="332.65,69.71 334.33,71.76 336.36,75.57 337.61,79.70 338.00,83.61 338.00,182.00"/>
        <lane id="se_e1_1" index="1" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="330.52,71.45 332.03,73.29 333.80,76.62 334.90,80.24 335.25,83.74 335.25,182.00"/>
        <lane id="se_e1_2" index="2" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="327.81,73.67 329.10,75.24 330.55,77.97 331.45,80.93 331.75,83.91 331.75,182.00"/>
    </edge>
    <edge id="se_s1" from="se" to="s1" priority="2" shape="325.90,74.10 323.78,72.36 321.36,71.07 318.73,70.27 316.00,70.00 200.00,70.00">
        <lane id="se_s1_0" index="0" allow="pedestrian" speed="13.89" length="104.65" width="2.00" shape="320.14,79.72 319.32,79.05 318.29,78.50 317.16,78.15 315.61,78.00 218.00,78.00"/>
        <lane id="se_s1_1" index="1" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="321.88,77.60 320.85,76.75 319.34,75.94 317.70,75.44 315.74,75.25 218.00,75.25"/>
        <lane id="se_s1_2" index="2" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="324.10,74.89 322.80,73.82 320.69,72.69 318.39,71.99 315.91,71.75 218.00,71.75"/>
    </edge>
    <edge id="sw_s1" from="sw" to="s1" priority="2" shape="74.10,74.10 76.22,72.36 78.64,71.07 81.27,70.27 84.00,70.00 200.00,70.00">
        <lane id="sw_s1_0" index="0" allow="pedestrian" speed="13.89" length="111.54" width="2.00" shape="69.71,67.35 71.76,65.67 75.57,63.64 79.70,62.39 83.61,62.00 182.00,62.00"/>
        <lane id="sw_s1_1" index="1" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="71.45,69.48 73.29,67.97 76.62,66.20 80.24,65.10 83.74,64.75 182.00,64.75"/>
        <lane id="sw_s1_2" index="2" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="73.67,72.19 75.24,70.90 77.97,69.45 80.93,68.55 83.91,68.25 182.00,68.25"/>
    </edge>
    <edge id="sw_w1" from="sw" to="w1" priority="2" shape="74.10,74.10 72.36,76.22 71.07,78.64 70.27,81.27 70.00,84.00 70.00,200.00">
        <lane id="sw_w1_0" index="0" allow="pedestrian" speed="13.89" length="104.65" width="2.00" shape="79.72,79.86 79.05,80.68 78.50,81.71 78.15,82.84 78.00,84.39 78.00,182.00"/>
        <lane id="sw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="77.60,78.12 76.75,79.15 75.94,80.66 75.44,82.30 75.25,84.26 75.25,182.00"/>
        <lane id="sw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="74.89,75.90 73.82,77.20 72.69,79.31 71.99,81.61 71.75,84.09 71.75,182.00"/>
    </edge>
    <edge id="w1_nw" from="w1" to="nw" priority="2" shape="70.00,200.00 70.00,316.00 70.27,318.73 71.07,321.36 72.36,323.78 74.10,325.90">
        <lane id="w1_nw_0" index="0" allow="pedestrian" speed="13.89" length="104.65" width="2.00" shape="78.00,218.00 78.00,315.61 78.15,317.16 78.50,318.29 79.05,319.32 79.72,320.14"/>
        <lane id="w1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="75.25,218.00 75.25,315.74 75.44,317.70 75.94,319.34 76.75,320.85 77.60,321.88"/>
        <lane id="w1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="104.65" width="3.50" shape="71.75,218.00 71.75,315.91 71.99,318.39 72.69,320.69 73.82,322.80 74.89,324.10"/>
    </edge>
    <edge id="w1_rW" from="w1" to="rW" priority="3">
        <lane id="w1_rW_0" index="0" allow="pedestrian" speed="13.89" length="79.15" width="2.00" shape="88.00,192.00 167.15,192.00"/>
        <lane id="w1_rW_1" index="1" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="88.00,194.75 167.15,194.75"/>
        <lane id="w1_rW_2" index="2" disallow="pedestrian" speed="13.89" length="79.15" width="3.50" shape="88.00,198.25 167.15,198.25"/>
    </edge>
    <edge id="w1_sw" from="w1" to="sw" priority="2" shape="70.00,200.00 70.00,84.00 70.27,81.27 71.07,78.64 72.36,76.22 74.10,74.10">
        <lane id="w1_sw_0" index="0" allow="pedestrian" speed="13.89" length="111.54" width="2.00" shape="62.00,182.00 62.00,83.61 62.39,79.70 63.64,75.57 65.67,71.76 67.35,69.71"/>
        <lane id="w1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="64.75,182.00 64.75,83.74 65.10,80.24 66.20,76.62 67.97,73.29 69.48,71.45"/>
        <lane id="w1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="111.54" width="3.50" shape="68.25,182.00 68.25,83.91 68.55,80.93 69.45,77.97 70.90,75.24 72.19,73.67"/>
    </edge>
    <edge id="x1_d1" from="x1" to="d1" priority="1" shape="455.09,334.52 456.81,336.84 458.03,339.46 458.68,342.27 458.74,345.16 450.00,450.00">
        <lane id="x1_d1_0" index="0" allow="pedestrian" speed="11.11" length="97.58" width="2.00" shape="459.05,332.31 460.70,334.53 462.31,337.99 463.17,341.71 463.24,345.30 456.22,429.59"/>
        <lane id="x1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="97.58" width="3.50" shape="456.84,333.95 458.32,335.94 459.69,338.89 460.43,342.05 460.49,345.21 453.48,429.36"/>
    </edge>
    <edge id="x1_five" from="x1" to="five" priority="1" shape="455.09,334.52 452.92,332.61 450.41,331.18 447.66,330.30 444.78,330.00 330.00,330.00">
        <lane id="x1_five_0" index="0" allow="pedestrian" speed="11.11" length="101.22" width="2.00" shape="451.68,337.51 450.29,336.29 448.59,335.32 446.73,334.73 444.55,334.50 352.28,334.50"/>
        <lane id="x1_five_1" index="1" disallow="pedestrian" speed="11.11" length="101.22" width="3.50" shape="453.50,335.45 451.90,334.04 449.70,332.79 447.30,332.02 444.69,331.75 352.28,331.75"/>
    </edge>
    <edge id="y1_d1" from="y1" to="d1" priority="1" shape="334.52,455.09 336.84,456.81 339.46,458.03 342.27,458.68 345.16,458.74 450.00,450.00">
        <lane id="y1_d1_0" index="0" allow="pedestrian" speed="11.11" length="93.06" width="2.00" shape="337.67,451.82 339.15,452.92 340.93,453.75 342.83,454.19 345.02,454.24 428.84,447.25"/>
        <lane id="y1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="93.06" width="3.50" shape="336.03,454.03 337.74,455.30 340.03,456.37 342.49,456.93 345.11,456.99 429.07,449.99"/>
    </edge>
    <edge id="y1_five" from="y1" to="five" priority="1" shape="334.52,455.09 332.61,452.92 331.18,450.41 330.30,447.66 330.00,444.78 330.00,330.00">
        <lane id="y1_five_0" index="0" allow="pedestrian" speed="11.11" length="105.74" width="2.00" shape="330.76,457.63 328.93,455.55 327.04,452.23 325.87,448.59 325.50,445.01 325.50,352.28"/>
        <lane id="y1_five_1" index="1" disallow="pedestrian" speed="11.11" length="105.74" width="3.50" shape="332.82,455.81 331.18,453.94 329.57,451.12 328.58,448.02 328.25,444.87 328.25,352.28"/>
    </edge>

    <tlLogic id="e1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="five" type="static" programID="0" offset="0">
        <phase duration="11" state="gGGggrrrrrrrrrGGGgrrrrrrrrG"/>
        <phase duration="5"  state="gGGggrrrrrrrrrGGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrrrrrryyygrrrrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrrrrrGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrrrrrryrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrrrrrrGGGGgrrrrgGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrGGGGgrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyygrrrryyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrrrGrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrryrrrrrryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrrgGGgrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="w1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>

    <junction id="d1" type="priority" x="450.00" y="450.00" incLanes="x1_d1_0 x1_d1_1 five_d1_0 five_d1_1 y1_d1_0 y1_d1_1 :d1_w1_0 :d1_w2_0 :d1_w0_0" intLanes=":d1_0_0 :d1_6_0 :d1_2_0 :d1_3_0 :d1_7_0 :d1_8_0 :d1_c0_0 :d1_c1_0 :d1_c2_0" shape="457.21,429.67 446.25,428.76 445.85,431.32 445.13,433.03 444.10,433.89 442.76,433.90 441.11,433.06 439.14,431.36 431.36,439.14 433.06,441.11 433.90,442.76 433.89,444.10 433.03,445.13 431.32,445.85 428.76,446.25 429.67,457.21 437.50,455.86 444.03,453.21 449.27,449.27 453.21,444.03 455.86,437.50" radius="9.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="e1" type="traffic_light" x="330.00" y="200.00" incLanes="five_e1_0 five_e1_1 five_e1_2 se_e1_0 se_e1_1 se_e1_2 rE_e1_0 rE_e1_1 rE_e1_2 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_9_0 :e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_10_0 :e1_11_0 :e1_11_1 :e1_12_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="321.00,218.00 339.00,218.00 339.00,182.00 321.00,182.00 320.75,184.75 320.00,187.00 318.75,188.75 317.00,190.00 314.75,190.75 312.00,191.00 312.00,209.00 314.75,209.25 317.00,210.00 318.75,211.25 320.00,213.00 320.75,215.25" radius="9.00">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="five" type="traffic_light" x="330.00" y="330.00" incLanes="y1_five_0 y1_five_1 d1_five_0 d1_five_1 x1_five_0 x1_five_1 e1_five_0 e1_five_1 e1_five_2 n1_five_0 n1_five_1 n1_five_2 :five_w1_0 :five_w2_0 :five_w3_0 :five_w4_0 :five_w0_0" intLanes=":five_22_0 :five_1_0 :five_1_1 :five_23_0 :five_24_0 :five_25_0 :five_26_0 :five_27_0 :five_28_0 :five_29_0 :five_30_0 :five_11_0 :five_11_1 :five_31_0 :five_32_0 :five_33_0 :five_16_0 :five_34_0 :five_35_0 :five_19_0 :five_36_0 :five_37_0 :five_c0_0 :five_c1_0 :five_c2_0 :five_c3_0 :five_c4_0" shape="324.50,352.28 335.50,352.28 335.68,349.70 336.21,347.99 337.09,347.12 338.33,347.11 339.92,347.95 341.86,349.64 349.64,341.86 347.95,339.92 347.11,338.33 347.12,337.09 347.99,336.21 349.70,335.68 352.28,335.50 352.28,324.50 348.22,324.15 344.90,323.11 342.32,321.38 340.48,318.94 339.37,315.82 339.00,312.00 321.00,312.00 320.75,314.75 320.00,317.00 318.75,318.75 317.00,320.00 314.75,320.75 312.00,321.00 312.00,339.00 315.82,339.37 318.94,340.48 321.38,342.32 323.11,344.90 324.15,348.22" radius="9.00">
        <request index="0"  response="100010000000000000001000000" foes="100010000000001100001000000" cont="1"/>
        <request index="1"  response="010011101000000000001000000" foes="010011111100011100011000000" cont="0"/>
        <request index="2"  response="010011100000010000011000000" foes="010011111100011100011000000" cont="0"/>
        <request index="3"  response="001011100011110000111000000" foes="001011110011111100111000000" cont="1"/>
        <request index="4"  response="000111100011000011111000000" foes="000111100011000011111000000" cont="1"/>
        <request index="5"  response="000111000010000010000000000" foes="000111000010000010000000000" cont="1"/>
        <request index="6"  response="100101000010001110000011111" foes="100101000010001110000011111" cont="1"/>
        <request index="7"  response="010100110110011110000011110" foes="010100110110011110000011110" cont="1"/>
        <request index="8"  response="001100110001111110000011000" foes="001100110001111110000011000" cont="1"/>
        <request index="9"  response="001100000001000000000010000" foes="001100100001000000000010000" cont="1"/>
        <request index="10" response="001010000011000000111110000" foes="001011100011000000111110000" cont="1"/>
        <request index="11" response="101000000111000000111001111" foes="101001100111000000111001111" cont="0"/>
        <request index="12" response="101000000111000000110001111" foes="101001100111000000111001111" cont="0"/>
        <request index="13" response="011000010111000000110001110" foes="011000010111000000110001110" cont="1"/>
        <request index="14" response="011000000000000000100000000" foes="011000010000000000100001000" cont="1"/>
        <request index="15" response="010100100000010011100000000" foes="010100110000011111100011000" cont="1"/>
        <request index="16" response="010011100000010010011100000" foes="010011110000011110011111000" cont="0"/>
        <request index="17" response="110001100000010000010000110" foes="110001110000011100010000110" cont="1"/>
        <request index="18" response="110000000000000000000000110" foes="110000000000000000000000110" cont="1"/>
        <request index="19" response="101000000111100000110001110" foes="101000000111110000110001110" cont="0"/>
        <request index="20" response="100100000111001111110011110" foes="100100000111001111110011110" cont="1"/>
        <request index="21" response="100010000110001110001111110" foes="100010000110001110001111110" cont="1"/>
        <request index="22" response="000000000000000000000000000" foes="000001000010000010000111111" cont="0"/>
        <request index="23" response="000000000000000000000000000" foes="000000100001000001111110000" cont="0"/>
        <request index="24" response="000000000000000000000000000" foes="000000010000111111100001000" cont="0"/>
        <request index="25" response="000000000000000000000000000" foes="000000001111110000010000110" cont="0"/>
        <request index="26" response="000000000000000000000000000" foes="000001111100001100001000001" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="200.00" y="330.00" incLanes="five_n1_0 five_n1_1 five_n1_2 rN_n1_0 rN_n1_1 rN_n1_2 nw_n1_0 nw_n1_1 nw_n1_2 :n1_w1_0 :n1_w2_0 :n1_w0_0" intLanes=":n1_0_0 :n1_0_1 :n1_2_0 :n1_10_0 :n1_10_1 :n1_5_0 :n1_6_0 :n1_6_1 :n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0 :n1_c2_0" shape="218.00,339.00 218.00,321.00 215.25,320.75 213.00,320.00 211.25,318.75 210.00,317.00 209.25,314.75 209.00,312.00 191.00,312.00 190.75,314.75 190.00,317.00 188.75,318.75 187.00,320.00 184.75,320.75 182.00,321.00 182.00,339.00" radius="9.00">
        <request index="0"  response="0000000100000" foes="1010000100000" cont="0"/>
        <request index="1"  response="0000000100000" foes="1010000100000" cont="0"/>
        <request index="2"  response="0101111100000" foes="0111111100000" cont="0"/>
        <request index="3"  response="0010000000000" foes="0111100000000" cont="1"/>
        <request index="4"  response="0010000000000" foes="0111100000000" cont="1"/>
        <request index="5"  response="1000000000000" foes="1101100000111" cont="0"/>
        <request index="6"  response="0100000000000" foes="1100000000100" cont="0"/>
        <request index="7"  response="0100000000000" foes="1100000000100" cont="0"/>
        <request index="8"  response="0000000111000" foes="1010000111100" cont="0"/>
        <request index="9"  response="0000000111000" foes="1010000111100" cont="0"/>
        <request index="10" response="0001100000111" foes="0001100011111" cont="0"/>
        <request index="11" response="0000000111000" foes="0000011111100" cont="0"/>
        <request index="12" response="0001111000011" foes="0001111100011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="74.10" y="325.90" incLanes="n1_nw_0 n1_nw_1 n1_nw_2 w1_nw_0 w1_nw_1 w1_nw_2 :nw_w1_0" intLanes=":nw_0_0 :nw_0_1 :nw_2_0 :nw_2_1 :nw_c0_0" shape="69.08,333.42 80.49,319.51 66.58,330.92 67.42,331.93 67.74,332.26 68.07,332.58 68.49,332.94" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="rE" type="priority" x="220.00" y="200.00" incLanes="e1_rE_0 e1_rE_1 e1_rE_2 rS_rE_0 rS_rE_1 :rE_w1_0" intLanes=":rE_0_0 :rE_4_0 :rE_4_1 :rE_3_0 :rE_c0_0" shape="232.85,209.00 232.85,191.00 230.84,190.79 228.72,190.15 226.51,189.08 224.19,187.58 221.78,185.66 219.27,183.31 212.62,184.51 218.49,189.55 222.02,194.73 223.20,200.00 222.02,205.27 218.49,210.45 212.62,215.49 219.27,216.69 221.78,214.34 224.19,212.42 226.51,210.92 228.72,209.85 230.84,209.21" radius="9.00">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="200.00" y="220.00" incLanes="n1_rN_0 n1_rN_1 n1_rN_2 rE_rN_0 rE_rN_1 :rN_w1_0" intLanes=":rN_0_0 :rN_4_0 :rN_4_1 :rN_3_0 :rN_c0_0" shape="191.00,232.85 209.00,232.85 209.21,230.84 209.85,228.72 210.92,226.51 212.42,224.19 214.34,221.78 216.69,219.27 215.49,212.62 210.45,218.49 205.27,222.02 200.00,223.20 194.73,222.02 189.55,218.49 184.51,212.62 183.31,219.27 185.66,221.78 187.58,224.19 189.08,226.51 190.15,228.72 190.79,230.84" radius="9.00">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="200.00" y="180.00" incLanes="s1_rS_0 s1_rS_1 s1_rS_2 rW_rS_0 rW_rS_1 :rS_w1_0" intLanes=":rS_0_0 :rS_4_0 :rS_4_1 :rS_3_0 :rS_c0_0" shape="215.49,187.38 216.69,180.73 214.34,178.22 212.42,175.81 210.92,173.49 209.85,171.28 209.21,169.16 209.00,167.15 191.00,167.15 190.79,169.16 190.15,171.28 189.08,173.49 187.58,175.81 185.66,178.22 183.31,180.73 184.51,187.38 189.55,181.51 194.73,177.98 200.00,176.80 205.27,177.98 210.45,181.51" radius="9.00">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="180.00" y="200.00" incLanes="rN_rW_0 rN_rW_1 w1_rW_0 w1_rW_1 w1_rW_2 :rW_w0_0" intLanes=":rW_4_0 :rW_4_1 :rW_2_0 :rW_3_0 :rW_c0_0" shape="180.73,216.69 187.38,215.49 181.51,210.45 177.98,205.27 176.80,200.00 177.98,194.73 181.51,189.55 187.38,184.51 180.73,183.31 178.22,185.66 175.81,187.58 173.49,189.08 171.28,190.15 169.16,190.79 167.15,191.00 167.15,209.00 169.16,209.21 171.28,209.85 173.49,210.92 175.81,212.42 178.22,214.34" radius="9.00">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="10100" foes="10100" cont="0"/>
        <request index="4" response="00000" foes="01011" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="200.00" y="70.00" incLanes="rS_s1_0 rS_s1_1 rS_s1_2 se_s1_0 se_s1_1 se_s1_2 sw_s1_0 sw_s1_1 sw_s1_2 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_10_0 :s1_10_1 :s1_2_0 :s1_3_0 :s1_3_1 :s1_5_0 :s1_5_1 :s1_7_0 :s1_7_1 :s1_9_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="191.00,88.00 209.00,88.00 209.25,85.25 210.00,83.00 211.25,81.25 213.00,80.00 215.25,79.25 218.00,79.00 218.00,61.00 182.00,61.00 182.00,79.00 184.75,79.25 187.00,80.00 188.75,81.25 190.00,83.00 190.75,85.25" radius="9.00">
        <request index="0"  response="1000000000000" foes="1010001100000" cont="1"/>
        <request index="1"  response="1000000000000" foes="1010001100000" cont="1"/>
        <request index="2"  response="0100000000000" foes="0111111100000" cont="0"/>
        <request index="3"  response="0010000000000" foes="0111000000000" cont="0"/>
        <request index="4"  response="0010000000000" foes="0111000000000" cont="0"/>
        <request index="5"  response="0000000000111" foes="1101000000111" cont="0"/>
        <request index="6"  response="0000000000111" foes="1101000000111" cont="0"/>
        <request index="7"  response="0000000000100" foes="1100000000100" cont="0"/>
        <request index="8"  response="0000000000100" foes="1100000000100" cont="0"/>
        <request index="9"  response="0010001111100" foes="1010001111100" cont="0"/>
        <request index="10" response="0000000000111" foes="0001000011111" cont="0"/>
        <request index="11" response="0000111111000" foes="0000111111100" cont="0"/>
        <request index="12" response="0001111100000" foes="0001111100011" cont="0"/>
    </junction>
    <junction id="se" type="priority" x="325.90" y="74.10" incLanes="e1_se_0 e1_se_1 e1_se_2 s1_se_0 s1_se_1 s1_se_2 :se_w1_0" intLanes=":se_0_0 :se_0_1 :se_2_0 :se_2_1 :se_c0_0" shape="319.51,80.49 333.42,69.08 332.58,68.07 332.26,67.74 331.93,67.42 331.51,67.06 330.92,66.58" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="74.10" y="74.10" incLanes="s1_sw_0 s1_sw_1 s1_sw_2 w1_sw_0 w1_sw_1 w1_sw_2 :sw_w1_0" intLanes=":sw_0_0 :sw_0_1 :sw_2_0 :sw_2_1 :sw_c0_0" shape="80.49,80.49 69.08,66.58 68.07,67.42 67.74,67.74 67.42,68.07 67.06,68.49 66.58,69.08" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="w1" type="traffic_light" x="70.00" y="200.00" incLanes="nw_w1_0 nw_w1_1 nw_w1_2 rW_w1_0 rW_w1_1 rW_w1_2 sw_w1_0 sw_w1_1 sw_w1_2 :w1_w1_0 :w1_w2_0 :w1_w0_0" intLanes=":w1_0_0 :w1_0_1 :w1_9_0 :w1_10_0 :w1_10_1 :w1_11_0 :w1_12_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0 :w1_c2_0" shape="61.00,218.00 79.00,218.00 79.25,215.25 80.00,213.00 81.25,211.25 83.00,210.00 85.25,209.25 88.00,209.00 88.00,191.00 85.25,190.75 83.00,190.00 81.25,188.75 80.00,187.00 79.25,184.75 79.00,182.00 61.00,182.00" radius="9.00">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="x1" type="priority" x="455.09" y="334.52" incLanes="d1_x1_0 d1_x1_1 five_x1_0 five_x1_1 :x1_w1_0" intLanes=":x1_0_0 :x1_1_0 :x1_c0_0" shape="451.02,338.26 459.86,331.71 459.34,331.03 459.14,330.80 458.93,330.58 458.66,330.33 458.29,330.01" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="y1" type="priority" x="334.52" y="455.09" incLanes="d1_y1_0 d1_y1_1 five_y1_0 five_y1_1 :y1_w1_0" intLanes=":y1_0_0 :y1_1_0 :y1_c0_0" shape="331.71,459.86 338.26,451.02 330.01,458.29 330.58,458.93 330.80,459.14 331.03,459.34 331.32,459.56" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <junction id=":d1_6_0" type="internal" x="451.18" y="436.46" incLanes=":d1_1_0 y1_d1_1" intLanes=":d1_3_0 :d1_4_0 :d1_5_0 :d1_c0_0 :d1_c1_0"/>
    <junction id=":d1_7_0" type="internal" x="436.50" y="439.66" incLanes=":d1_4_0" intLanes=":d1_1_0 :d1_c1_0 :d1_c2_0"/>
    <junction id=":d1_8_0" type="internal" x="449.11" y="433.01" incLanes=":d1_5_0" intLanes=":d1_1_0 :d1_2_0 :d1_3_0 :d1_c0_0 :d1_c2_0"/>
    <junction id=":e1_9_0" type="internal" x="316.00" y="205.82" incLanes=":e1_0_0" intLanes=":e1_c0_0 :e1_c2_0"/>
    <junction id=":e1_10_0" type="internal" x="330.89" y="188.01" incLanes=":e1_5_0 five_e1_1 five_e1_2" intLanes=":e1_1_0 :e1_1_1 :e1_8_0 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_0" type="internal" x="324.18" y="186.00" incLanes=":e1_6_0" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_1" type="internal" x="327.68" y="186.00" incLanes=":e1_6_1" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_12_0" type="internal" x="331.18" y="214.00" incLanes=":e1_8_0" intLanes=":e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_5_0 :e1_c0_0 :e1_c2_0"/>
    <junction id=":five_22_0" type="internal" x="316.00" y="335.85" incLanes=":five_0_0" intLanes=":five_6_0 :five_11_0 :five_11_1 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":five_23_0" type="internal" x="329.97" y="341.41" incLanes=":five_3_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_16_0 :five_19_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_24_0" type="internal" x="329.54" y="347.21" incLanes=":five_4_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_25_0" type="internal" x="332.20" y="348.28" incLanes=":five_5_0" intLanes=":five_10_0 :five_16_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_26_0" type="internal" x="316.00" y="335.55" incLanes=":five_6_0" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_21_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_27_0" type="internal" x="328.69" y="316.00" incLanes=":five_7_0" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_28_0" type="internal" x="348.28" y="329.27" incLanes=":five_8_0" intLanes=":five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_19_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_29_0" type="internal" x="344.48" y="341.37" incLanes=":five_9_0" intLanes=":five_4_0 :five_15_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_30_0" type="internal" x="332.32" y="348.28" incLanes=":five_10_0" intLanes=":five_4_0 :five_5_0 :five_6_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_31_0" type="internal" x="340.61" y="329.95" incLanes=":five_13_0 n1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_32_0" type="internal" x="348.28" y="327.70" incLanes=":five_14_0" intLanes=":five_3_0 :five_8_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_33_0" type="internal" x="344.48" y="341.37" incLanes=":five_15_0" intLanes=":five_3_0 :five_4_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_34_0" type="internal" x="330.89" y="318.01" incLanes=":five_17_0 y1_five_1" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_6_0 :five_7_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_21_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_35_0" type="internal" x="324.18" y="316.00" incLanes=":five_18_0" intLanes=":five_1_0 :five_1_1 :five_7_0 :five_13_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_36_0" type="internal" x="319.75" y="329.11" incLanes=":five_20_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_15_0 :five_16_0 :five_17_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_37_0" type="internal" x="316.97" y="329.11" incLanes=":five_21_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_5_0 :five_6_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":n1_10_0" type="internal" x="214.00" y="324.18" incLanes=":n1_3_0" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":n1_10_1" type="internal" x="214.00" y="327.68" incLanes=":n1_3_1" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":rE_4_0" type="internal" x="228.85" y="194.07" incLanes=":rE_1_0" intLanes=":rE_c0_0"/>
    <junction id=":rE_4_1" type="internal" x="228.85" y="196.44" incLanes=":rE_1_1" intLanes=":rE_c0_0"/>
    <junction id=":rN_4_0" type="internal" x="205.93" y="228.85" incLanes=":rN_1_0" intLanes=":rN_c0_0"/>
    <junction id=":rN_4_1" type="internal" x="203.56" y="228.85" incLanes=":rN_1_1" intLanes=":rN_c0_0"/>
    <junction id=":rS_4_0" type="internal" x="194.07" y="171.15" incLanes=":rS_1_0" intLanes=":rS_c0_0"/>
    <junction id=":rS_4_1" type="internal" x="196.44" y="171.15" incLanes=":rS_1_1" intLanes=":rS_c0_0"/>
    <junction id=":rW_4_0" type="internal" x="171.15" y="205.93" incLanes=":rW_0_0" intLanes=":rW_c0_0"/>
    <junction id=":rW_4_1" type="internal" x="171.15" y="203.56" incLanes=":rW_0_1" intLanes=":rW_c0_0"/>
    <junction id=":s1_10_0" type="internal" x="186.00" y="75.82" incLanes=":s1_0_0" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":s1_10_1" type="internal" x="186.00" y="72.32" incLanes=":s1_0_1" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":w1_9_0" type="internal" x="69.11" y="211.99" incLanes=":w1_2_0 sw_w1_1 sw_w1_2" intLanes=":w1_5_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_0" type="internal" x="75.82" y="214.00" incLanes=":w1_3_0" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_1" type="internal" x="72.32" y="214.00" incLanes=":w1_3_1" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_11_0" type="internal" x="68.82" y="186.00" incLanes=":w1_5_0" intLanes=":w1_0_0 :w1_0_1 :w1_2_0 :w1_7_0 :w1_7_1 :w1_c1_0 :w1_c2_0"/>
    <junction id=":w1_12_0" type="internal" x="84.00" y="194.18" incLanes=":w1_6_0" intLanes=":w1_c1_0 :w1_c2_0"/>

    <connection from="d1_five" to="five_y1" fromLane="1" toLane="1" via=":five_5_0" tl="five" linkIndex="5" dir="r" state="o"/>
    <connection from="d1_five" to="five_n1" fromLane="1" toLane="1" via=":five_6_0" tl="five" linkIndex="6" dir="R" state="o"/>
    <connection from="d1_five" to="five_e1" fromLane="1" toLane="2" via=":five_7_0" tl="five" linkIndex="7" dir="L" state="o"/>
    <connection from="d1_five" to="five_x1" fromLane="1" toLane="1" via=":five_8_0" tl="five" linkIndex="8" dir="l" state="o"/>
    <connection from="d1_x1" to="x1_five" fromLane="1" toLane="1" via=":x1_0_0" dir="s" state="M"/>
    <connection from="d1_y1" to="y1_five" fromLane="1" toLane="1" via=":y1_0_0" dir="s" state="M"/>
    <connection from="e1_five" to="five_x1" fromLane="1" toLane="1" via=":five_14_0" tl="five" linkIndex="14" dir="r" state="o"/>
    <connection from="e1_five" to="five_d1" fromLane="1" toLane="1" via=":five_15_0" tl="five" linkIndex="15" dir="R" state="o"/>
    <connection from="e1_five" to="five_y1" fromLane="1" toLane="1" via=":five_16_0" tl="five" linkIndex="16" dir="s" state="o"/>
    <connection from="e1_five" to="five_n1" fromLane="2" toLane="2" via=":five_17_0" tl="five" linkIndex="17" dir="l" state="o"/>
    <connection from="e1_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e1_se" to="se_s1" fromLane="1" toLane="1" via=":se_0_0" dir="s" state="M"/>
    <connection from="e1_se" to="se_s1" fromLane="2" toLane="2" via=":se_0_1" dir="s" state="M"/>
    <connection from="five_d1" to="d1_x1" fromLane="1" toLane="1" via=":d1_2_0" dir="r" state="m"/>
    <connection from="five_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_3_0" dir="l" state="m"/>
    <connection from="five_e1" to="e1_rE" fromLane="1" toLane="1" via=":e1_0_0" tl="e1" linkIndex="0" dir="r" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_1_0" tl="e1" linkIndex="1" dir="s" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_1_1" tl="e1" linkIndex="2" dir="s" state="o"/>
    <connection from="five_n1" to="n1_nw" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="m"/>
    <connection from="five_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_0_1" dir="s" state="m"/>
    <connection from="five_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_2_0" dir="l" state="m"/>
    <connection from="five_x1" to="x1_d1" fromLane="1" toLane="1" via=":x1_1_0" dir="s" state="M"/>
    <connection from="five_y1" to="y1_d1" fromLane="1" toLane="1" via=":y1_1_0" dir="s" state="M"/>
    <connection from="n1_five" to="five_e1" fromLane="1" toLane="1" via=":five_18_0" tl="five" linkIndex="18" dir="r" state="o"/>
    <connection from="n1_five" to="five_x1" fromLane="1" toLane="1" via=":five_19_0" tl="five" linkIndex="19" dir="s" state="o"/>
    <connection from="n1_five" to="five_d1" fromLane="2" toLane="1" via=":five_20_0" tl="five" linkIndex="20" dir="L" state="o"/>
    <connection from="n1_five" to="five_y1" fromLane="2" toLane="1" via=":five_21_0" tl="five" linkIndex="21" dir="l" state="o"/>
    <connection from="n1_nw" to="nw_w1" fromLane="1" toLane="1" via=":nw_0_0" dir="s" state="M"/>
    <connection from="n1_nw" to="nw_w1" fromLane="2" toLane="2" via=":nw_0_1" dir="s" state="M"/>
    <connection from="n1_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="nw_n1" to="n1_rN" fromLane="1" toLane="1" via=":n1_6_0" dir="r" state="m"/>
    <connection from="nw_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_6_1" dir="r" state="m"/>
    <connection from="nw_n1" to="n1_five" fromLane="2" toLane="1" via=":n1_8_0" dir="s" state="m"/>
    <connection from="nw_n1" to="n1_five" fromLane="2" toLane="2" via=":n1_8_1" dir="s" state="m"/>
    <connection from="nw_w1" to="w1_sw" fromLane="1" toLane="1" via=":w1_0_0" tl="w1" linkIndex="0" dir="s" state="o"/>
    <connection from="nw_w1" to="w1_sw" fromLane="2" toLane="2" via=":w1_0_1" tl="w1" linkIndex="1" dir="s" state="o"/>
    <connection from="nw_w1" to="w1_rW" fromLane="2" toLane="2" via=":w1_2_0" tl="w1" linkIndex="2" dir="l" state="o"/>
    <connection from="rE_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_6_0" tl="e1" linkIndex="6" dir="r" state="o"/>
    <connection from="rE_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_6_1" tl="e1" linkIndex="7" dir="r" state="o"/>
    <connection from="rE_e1" to="e1_five" fromLane="2" toLane="2" via=":e1_8_0" tl="e1" linkIndex="8" dir="l" state="o"/>
    <connection from="rE_rN" to="rN_n1" fromLane="1" toLane="1" via=":rN_1_0" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_n1" fromLane="1" toLane="2" via=":rN_1_1" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_3_0" dir="s" state="M"/>
    <connection from="rN_n1" to="n1_five" fromLane="1" toLane="1" via=":n1_3_0" dir="r" state="m"/>
    <connection from="rN_n1" to="n1_five" fromLane="2" toLane="2" via=":n1_3_1" dir="r" state="m"/>
    <connection from="rN_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_5_0" dir="l" state="m"/>
    <connection from="rN_rW" to="rW_w1" fromLane="1" toLane="1" via=":rW_0_0" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_w1" fromLane="1" toLane="2" via=":rW_0_1" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_2_0" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_e1" fromLane="1" toLane="1" via=":rE_1_0" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_e1" fromLane="1" toLane="2" via=":rE_1_1" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_3_0" dir="s" state="M"/>
    <connection from="rS_s1" to="s1_sw" fromLane="1" toLane="1" via=":s1_0_0" dir="r" state="m"/>
    <connection from="rS_s1" to="s1_sw" fromLane="2" toLane="2" via=":s1_0_1" dir="r" state="m"/>
    <connection from="rS_s1" to="s1_se" fromLane="2" toLane="2" via=":s1_2_0" dir="l" state="m"/>
    <connection from="rW_rS" to="rS_s1" fromLane="1" toLane="1" via=":rS_1_0" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_s1" fromLane="1" toLane="2" via=":rS_1_1" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_3_0" dir="s" state="M"/>
    <connection from="rW_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_3_0" tl="w1" linkIndex="3" dir="r" state="o"/>
    <connection from="rW_w1" to="w1_nw" fromLane="2" toLane="2" via=":w1_3_1" tl="w1" linkIndex="4" dir="r" state="o"/>
    <connection from="rW_w1" to="w1_sw" fromLane="2" toLane="2" via=":w1_5_0" tl="w1" linkIndex="5" dir="l" state="o"/>
    <connection from="s1_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="s1_se" to="se_e1" fromLane="1" toLane="1" via=":se_2_0" dir="s" state="M"/>
    <connection from="s1_se" to="se_e1" fromLane="2" toLane="2" via=":se_2_1" dir="s" state="M"/>
    <connection from="s1_sw" to="sw_w1" fromLane="1" toLane="1" via=":sw_0_0" dir="s" state="M"/>
    <connection from="s1_sw" to="sw_w1" fromLane="2" toLane="2" via=":sw_0_1" dir="s" state="M"/>
    <connection from="se_e1" to="e1_five" fromLane="1" toLane="1" via=":e1_3_0" tl="e1" linkIndex="3" dir="s" state="o"/>
    <connection from="se_e1" to="e1_five" fromLane="2" toLane="2" via=":e1_3_1" tl="e1" linkIndex="4" dir="s" state="o"/>
    <connection from="se_e1" to="e1_rE" fromLane="2" toLane="2" via=":e1_5_0" tl="e1" linkIndex="5" dir="l" state="o"/>
    <connection from="se_s1" to="s1_rS" fromLane="1" toLane="1" via=":s1_3_0" dir="r" state="m"/>
    <connection from="se_s1" to="s1_rS" fromLane="2" toLane="2" via=":s1_3_1" dir="r" state="m"/>
    <connection from="se_s1" to="s1_sw" fromLane="2" toLane="1" via=":s1_5_0" dir="s" state="m"/>
    <connection from="se_s1" to="s1_sw" fromLane="2" toLane="2" via=":s1_5_1" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_se" fromLane="1" toLane="1" via=":s1_7_0" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_se" fromLane="2" toLane="2" via=":s1_7_1" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_rS" fromLane="2" toLane="2" via=":s1_9_0" dir="l" state="m"/>
    <connection from="sw_w1" to="w1_rW" fromLane="1" toLane="1" via=":w1_6_0" tl="w1" linkIndex="6" dir="r" state="o"/>
    <connection from="sw_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_7_0" tl="w1" linkIndex="7" dir="s" state="o"/>
    <connection from="sw_w1" to="w1_nw" fromLane="2" toLane="2" via=":w1_7_1" tl="w1" linkIndex="8" dir="s" state="o"/>
    <connection from="w1_nw" to="nw_n1" fromLane="1" toLane="1" via=":nw_2_0" dir="s" state="M"/>
    <connection from="w1_nw" to="nw_n1" fromLane="2" toLane="2" via=":nw_2_1" dir="s" state="M"/>
    <connection from="w1_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="w1_sw" to="sw_s1" fromLane="1" toLane="1" via=":sw_2_0" dir="s" state="M"/>
    <connection from="w1_sw" to="sw_s1" fromLane="2" toLane="2" via=":sw_2_1" dir="s" state="M"/>
    <connection from="x1_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_0_0" dir="L" state="M"/>
    <connection from="x1_d1" to="d1_five" fromLane="1" toLane="1" via=":d1_1_0" dir="l" state="m"/>
    <connection from="x1_five" to="five_d1" fromLane="1" toLane="1" via=":five_9_0" tl="five" linkIndex="9" dir="r" state="o"/>
    <connection from="x1_five" to="five_y1" fromLane="1" toLane="1" via=":five_10_0" tl="five" linkIndex="10" dir="R" state="o"/>
    <connection from="x1_five" to="five_n1" fromLane="1" toLane="1" via=":five_11_0" tl="five" linkIndex="11" dir="s" state="o"/>
    <connection from="x1_five" to="five_n1" fromLane="1" toLane="2" via=":five_11_1" tl="five" linkIndex="12" dir="s" state="o"/>
    <connection from="x1_five" to="five_e1" fromLane="1" toLane="2" via=":five_13_0" tl="five" linkIndex="13" dir="l" state="o"/>
    <connection from="y1_d1" to="d1_five" fromLane="1" toLane="1" via=":d1_4_0" dir="r" state="m"/>
    <connection from="y1_d1" to="d1_x1" fromLane="1" toLane="1" via=":d1_5_0" dir="R" state="M"/>
    <connection from="y1_five" to="five_n1" fromLane="1" toLane="1" via=":five_0_0" tl="five" linkIndex="0" dir="r" state="o"/>
    <connection from="y1_five" to="five_e1" fromLane="1" toLane="1" via=":five_1_0" tl="five" linkIndex="1" dir="s" state="o"/>
    <connection from="y1_five" to="five_e1" fromLane="1" toLane="2" via=":five_1_1" tl="five" linkIndex="2" dir="s" state="o"/>
    <connection from="y1_five" to="five_x1" fromLane="1" toLane="1" via=":five_3_0" tl="five" linkIndex="3" dir="L" state="o"/>
    <connection from="y1_five" to="five_d1" fromLane="1" toLane="1" via=":five_4_0" tl="five" linkIndex="4" dir="l" state="o"/>

    <connection from=":d1_0" to="d1_y1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":d1_1" to="d1_five" fromLane="0" toLane="1" via=":d1_6_0" dir="l" state="m"/>
    <connection from=":d1_6" to="d1_five" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":d1_2" to="d1_x1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":d1_3" to="d1_y1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d1_4" to="d1_five" fromLane="0" toLane="1" via=":d1_7_0" dir="r" state="m"/>
    <connection from=":d1_7" to="d1_five" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d1_5" to="d1_x1" fromLane="0" toLane="1" via=":d1_8_0" dir="R" state="m"/>
    <connection from=":d1_8" to="d1_x1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":e1_0" to="e1_rE" fromLane="0" toLane="1" via=":e1_9_0" dir="r" state="m"/>
    <connection from=":e1_9" to="e1_rE" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e1_1" to="e1_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_1" to="e1_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":e1_3" to="e1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_3" to="e1_five" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":e1_5" to="e1_rE" fromLane="0" toLane="2" via=":e1_10_0" dir="l" state="m"/>
    <connection from=":e1_10" to="e1_rE" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":e1_6" to="e1_se" fromLane="0" toLane="1" via=":e1_11_0" dir="r" state="m"/>
    <connection from=":e1_11" to="e1_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e1_6" to="e1_se" fromLane="1" toLane="2" via=":e1_11_1" dir="r" state="m"/>
    <connection from=":e1_11" to="e1_se" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":e1_8" to="e1_five" fromLane="0" toLane="2" via=":e1_12_0" dir="l" state="m"/>
    <connection from=":e1_12" to="e1_five" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":five_0" to="five_n1" fromLane="0" toLane="1" via=":five_22_0" dir="r" state="m"/>
    <connection from=":five_22" to="five_n1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_1" to="five_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_1" to="five_e1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":five_3" to="five_x1" fromLane="0" toLane="1" via=":five_23_0" dir="L" state="m"/>
    <connection from=":five_23" to="five_x1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":five_4" to="five_d1" fromLane="0" toLane="1" via=":five_24_0" dir="l" state="m"/>
    <connection from=":five_24" to="five_d1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":five_5" to="five_y1" fromLane="0" toLane="1" via=":five_25_0" dir="r" state="m"/>
    <connection from=":five_25" to="five_y1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_6" to="five_n1" fromLane="0" toLane="1" via=":five_26_0" dir="R" state="m"/>
    <connection from=":five_26" to="five_n1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":five_7" to="five_e1" fromLane="0" toLane="2" via=":five_27_0" dir="L" state="m"/>
    <connection from=":five_27" to="five_e1" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":five_8" to="five_x1" fromLane="0" toLane="1" via=":five_28_0" dir="l" state="m"/>
    <connection from=":five_28" to="five_x1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":five_9" to="five_d1" fromLane="0" toLane="1" via=":five_29_0" dir="r" state="m"/>
    <connection from=":five_29" to="five_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_10" to="five_y1" fromLane="0" toLane="1" via=":five_30_0" dir="R" state="m"/>
    <connection from=":five_30" to="five_y1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":five_11" to="five_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_11" to="five_n1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":five_13" to="five_e1" fromLane="0" toLane="2" via=":five_31_0" dir="l" state="m"/>
    <connection from=":five_31" to="five_e1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":five_14" to="five_x1" fromLane="0" toLane="1" via=":five_32_0" dir="r" state="m"/>
    <connection from=":five_32" to="five_x1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_15" to="five_d1" fromLane="0" toLane="1" via=":five_33_0" dir="R" state="m"/>
    <connection from=":five_33" to="five_d1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":five_16" to="five_y1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_17" to="five_n1" fromLane="0" toLane="2" via=":five_34_0" dir="l" state="m"/>
    <connection from=":five_34" to="five_n1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":five_18" to="five_e1" fromLane="0" toLane="1" via=":five_35_0" dir="r" state="m"/>
    <connection from=":five_35" to="five_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_19" to="five_x1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_20" to="five_d1" fromLane="0" toLane="1" via=":five_36_0" dir="L" state="m"/>
    <connection from=":five_36" to="five_d1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":five_21" to="five_y1" fromLane="0" toLane="1" via=":five_37_0" dir="l" state="m"/>
    <connection from=":five_37" to="five_y1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n1_0" to="n1_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="n1_nw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n1_2" to="n1_rN" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n1_3" to="n1_five" fromLane="0" toLane="1" via=":n1_10_0" dir="r" state="m"/>
    <connection from=":n1_10" to="n1_five" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n1_3" to="n1_five" fromLane="1" toLane="2" via=":n1_10_1" dir="r" state="m"/>
    <connection from=":n1_10" to="n1_five" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n1_5" to="n1_nw" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n1_6" to="n1_rN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_6" to="n1_rN" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n1_8" to="n1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_8" to="n1_five" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":nw_0" to="nw_w1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw_0" to="nw_w1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":nw_2" to="nw_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw_2" to="nw_n1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":rE_0" to="rE_rN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rE_1" to="rE_e1" fromLane="0" toLane="1" via=":rE_4_0" dir="r" state="m"/>
    <connection from=":rE_4" to="rE_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rE_1" to="rE_e1" fromLane="1" toLane="2" via=":rE_4_1" dir="r" state="m"/>
    <connection from=":rE_4" to="rE_e1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rE_3" to="rE_rN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rN_1" to="rN_n1" fromLane="0" toLane="1" via=":rN_4_0" dir="r" state="m"/>
    <connection from=":rN_4" to="rN_n1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rN_1" to="rN_n1" fromLane="1" toLane="2" via=":rN_4_1" dir="r" state="m"/>
    <connection from=":rN_4" to="rN_n1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rN_3" to="rN_rW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rS_1" to="rS_s1" fromLane="0" toLane="1" via=":rS_4_0" dir="r" state="m"/>
    <connection from=":rS_4" to="rS_s1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rS_1" to="rS_s1" fromLane="1" toLane="2" via=":rS_4_1" dir="r" state="m"/>
    <connection from=":rS_4" to="rS_s1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rS_3" to="rS_rE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_0" to="rW_w1" fromLane="0" toLane="1" via=":rW_4_0" dir="r" state="m"/>
    <connection from=":rW_4" to="rW_w1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rW_0" to="rW_w1" fromLane="1" toLane="2" via=":rW_4_1" dir="r" state="m"/>
    <connection from=":rW_4" to="rW_w1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rW_2" to="rW_rS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_3" to="rW_rS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s1_0" to="s1_sw" fromLane="0" toLane="1" via=":s1_10_0" dir="r" state="m"/>
    <connection from=":s1_10" to="s1_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s1_0" to="s1_sw" fromLane="1" toLane="2" via=":s1_10_1" dir="r" state="m"/>
    <connection from=":s1_10" to="s1_sw" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":s1_2" to="s1_se" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":s1_3" to="s1_rS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s1_3" to="s1_rS" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":s1_5" to="s1_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_5" to="s1_sw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":s1_7" to="s1_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_7" to="s1_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":s1_9" to="s1_rS" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":se_0" to="se_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_0" to="se_s1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":se_2" to="se_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_2" to="se_e1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sw_0" to="sw_w1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw_0" to="sw_w1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sw_2" to="sw_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw_2" to="sw_s1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":w1_0" to="w1_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_0" to="w1_sw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":w1_2" to="w1_rW" fromLane="0" toLane="2" via=":w1_9_0" dir="l" state="m"/>
    <connection from=":w1_9" to="w1_rW" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":w1_3" to="w1_nw" fromLane="0" toLane="1" via=":w1_10_0" dir="r" state="m"/>
    <connection from=":w1_10" to="w1_nw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_3" to="w1_nw" fromLane="1" toLane="2" via=":w1_10_1" dir="r" state="m"/>
    <connection from=":w1_10" to="w1_nw" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":w1_5" to="w1_sw" fromLane="0" toLane="2" via=":w1_11_0" dir="l" state="m"/>
    <connection from=":w1_11" to="w1_sw" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":w1_6" to="w1_rW" fromLane="0" toLane="1" via=":w1_12_0" dir="r" state="m"/>
    <connection from=":w1_12" to="w1_rW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_7" to="w1_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_7" to="w1_nw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":x1_0" to="x1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x1_1" to="x1_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":y1_0" to="y1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":y1_1" to="y1_d1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":d1_c0" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c1" to=":d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c2" to=":d1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w0" to=":d1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w0" to="d1_y1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x1_d1" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w1" to=":d1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w1" to="d1_x1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_d1" to=":d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w2" to=":d1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w2" to="d1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="y1_d1" to=":d1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c0" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c2" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w0" to=":e1_c2" fromLane="0" toLane="0" tl="e1" linkIndex="11" dir="s" state="M"/>
    <connection from=":e1_w0" to="e1_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_e1" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w1" to=":e1_c0" fromLane="0" toLane="0" tl="e1" linkIndex="9" dir="s" state="M"/>
    <connection from=":e1_w1" to="e1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_e1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w2" to=":e1_c1" fromLane="0" toLane="0" tl="e1" linkIndex="10" dir="s" state="M"/>
    <connection from=":e1_w2" to="e1_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rE_e1" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c0" to=":five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c1" to=":five_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c2" to=":five_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c3" to=":five_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c4" to=":five_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w0" to=":five_c4" fromLane="0" toLane="0" tl="five" linkIndex="26" dir="s" state="M"/>
    <connection from=":five_w0" to="five_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="y1_five" to=":five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w1" to=":five_c0" fromLane="0" toLane="0" tl="five" linkIndex="22" dir="s" state="M"/>
    <connection from=":five_w1" to="five_y1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_five" to=":five_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w2" to=":five_c1" fromLane="0" toLane="0" tl="five" linkIndex="23" dir="s" state="M"/>
    <connection from=":five_w2" to="five_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x1_five" to=":five_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w3" to=":five_c2" fromLane="0" toLane="0" tl="five" linkIndex="24" dir="s" state="M"/>
    <connection from=":five_w3" to="five_x1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_five" to=":five_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w4" to=":five_c3" fromLane="0" toLane="0" tl="five" linkIndex="25" dir="s" state="M"/>
    <connection from=":five_w4" to="five_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_five" to=":five_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c0" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c2" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to=":n1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w0" to="n1_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_n1" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to=":n1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w1" to="n1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_n1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w2" to=":n1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w2" to="n1_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_n1" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_c0" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w0" to="nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_nw" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w1" to=":nw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw_w1" to="nw_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_nw" to=":nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_c0" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w0" to="rE_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_rE" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to=":rE_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to="rE_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rS_rE" to=":rE_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_c0" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w0" to="rN_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_rN" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to=":rN_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to="rN_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rE_rN" to=":rN_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_c0" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w0" to="rS_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_rS" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to=":rS_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to="rS_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_rS" to=":rS_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_c0" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to=":rW_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to="rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_rW" to=":rW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_rW" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c0" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c2" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w0" to=":s1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w0" to="s1_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rS_s1" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w1" to=":s1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w1" to="s1_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_s1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w2" to=":s1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w2" to="s1_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_s1" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c0" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w0" to="se_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se_w1" to="se_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to="sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c0" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c2" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w0" to=":w1_c2" fromLane="0" toLane="0" tl="w1" linkIndex="11" dir="s" state="M"/>
    <connection from=":w1_w0" to="w1_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_w1" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w1" to=":w1_c0" fromLane="0" toLane="0" tl="w1" linkIndex="9" dir="s" state="M"/>
    <connection from=":w1_w1" to="w1_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_w1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w2" to=":w1_c1" fromLane="0" toLane="0" tl="w1" linkIndex="10" dir="s" state="M"/>
    <connection from=":w1_w2" to="w1_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_w1" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_c0" to=":x1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_w0" to="x1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_x1" to=":x1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_w1" to=":x1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x1_w1" to="x1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_x1" to=":x1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_c0" to=":y1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_w0" to="y1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_y1" to=":y1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_w1" to=":y1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":y1_w1" to="y1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_y1" to=":y1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
