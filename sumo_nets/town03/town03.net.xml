<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="70.00,70.00,460.00,460.00" origBoundary="70.00,70.00,460.00,460.00" projParameter="!"/>

    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="11.11" length="34.26" width="3.50" shape="453.31,431.35 451.30,440.33 446.98,446.98 440.33,451.30 431.35,453.31"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="8.54" length="6.86" width="3.50" shape="453.31,431.35 451.20,437.88"/>
    </edge>
    <edge id=":d1_6" function="internal">
        <lane id=":d1_6_0" index="0" disallow="pedestrian" speed="8.54" length="18.04" width="3.50" shape="451.20,437.88 446.84,441.39 441.25,441.52 435.43,437.90"/>
    </edge>
    <edge id=":d1_2" function="internal">
        <lane id=":d1_2_0" index="0" disallow="pedestrian" speed="7.58" length="19.28" width="3.50" shape="437.90,435.43 442.65,439.15 446.22,439.67 448.61,436.97 449.82,431.06"/>
    </edge>
    <edge id=":d1_3" function="internal">
        <lane id=":d1_3_0" index="0" disallow="pedestrian" speed="8.54" length="24.90" width="3.50" shape="437.90,435.43 441.52,441.25 441.39,446.84 437.88,451.20 431.35,453.31"/>
    </edge>
    <edge id=":d1_4" function="internal">
        <lane id=":d1_4_0" index="0" disallow="pedestrian" speed="7.58" length="15.25" width="3.50" shape="431.06,449.82 436.97,448.61 439.67,446.22 439.15,442.65 437.92,441.07"/>
    </edge>
    <edge id=":d1_5" function="internal">
        <lane id=":d1_5_0" index="0" disallow="pedestrian" speed="11.11" length="25.23" width="3.50" shape="431.06,449.82 438.73,448.11 444.41,444.41 448.11,438.73 448.94,435.00"/>
    </edge>
    <edge id=":d1_7" function="internal">
        <lane id=":d1_7_0" index="0" disallow="pedestrian" speed="7.58" length="4.03" width="3.50" shape="437.92,441.07 435.43,437.90"/>
    </edge>
    <edge id=":d1_8" function="internal">
        <lane id=":d1_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="448.94,435.00 449.82,431.06"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_x1 x1_d1">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="447.91,432.91 454.89,433.49" outlineShape="448.08,430.92 455.05,431.50 454.37,435.45 444.23,434.61 444.35,434.58 446.14,433.67 447.48,432.41"/>
    </edge>
    <edge id=":d1_c1" function="crossing" crossingEdges="d1_five five_d1">
        <lane id=":d1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="435.60,440.55 440.55,435.60" outlineShape="434.12,439.21 439.21,434.12 440.56,434.95 442.40,435.04 444.35,434.58 444.46,434.52 434.52,444.46 434.58,444.35 435.04,442.40 434.95,440.56"/>
    </edge>
    <edge id=":d1_c2" function="crossing" crossingEdges="d1_y1 y1_d1">
        <lane id=":d1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="433.49,454.89 432.91,447.91" outlineShape="431.50,455.05 430.92,448.08 430.91,447.98 430.92,448.08 432.41,447.48 433.67,446.14 434.58,444.35 434.61,444.23 435.45,454.37"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="22.37" width="4.00" shape="431.50,455.05 431.66,457.05 438.88,455.80 444.90,453.36 449.72,449.72 453.36,444.90 455.80,438.88 457.05,431.66 455.05,431.50 453.90,438.19 451.63,443.78 448.26,448.26 443.78,451.63 438.19,453.90"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="448.08,430.92 446.09,430.75 440.55,432.78 439.14,434.19 440.56,434.95 442.40,435.04 444.35,434.58 446.14,433.67 447.48,432.41"/>
    </edge>
    <edge id=":d1_w2" function="walkingarea">
        <lane id=":d1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="434.19,439.14 432.78,440.55 430.75,446.09 430.92,448.08 432.41,447.48 433.67,446.14 434.58,444.35 435.04,442.40 434.95,440.56"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="324.75,216.00 324.08,211.30 322.06,207.94 318.70,205.92 318.00,205.82"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="324.75,216.00 324.75,184.00"/>
        <lane id=":e1_1_1" index="1" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="328.25,216.00 328.25,184.00"/>
    </edge>
    <edge id=":e1_9" function="internal">
        <lane id=":e1_9_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="318.00,205.82 314.00,205.25"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="335.25,184.00 335.25,216.00"/>
        <lane id=":e1_3_1" index="1" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="331.75,184.00 331.75,216.00"/>
    </edge>
    <edge id=":e1_5" function="internal">
        <lane id=":e1_5_0" index="0" disallow="pedestrian" speed="11.18" length="6.07" width="3.50" shape="331.75,184.00 330.89,190.01"/>
    </edge>
    <edge id=":e1_10" function="internal">
        <lane id=":e1_10_0" index="0" disallow="pedestrian" speed="11.18" length="22.55" width="3.50" shape="330.89,190.01 330.64,191.77 327.31,197.31 321.77,200.64 314.00,201.75"/>
    </edge>
    <edge id=":e1_6" function="internal">
        <lane id=":e1_6_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="314.00,194.75 318.70,194.08 322.06,192.06 324.08,188.70 324.18,188.00"/>
        <lane id=":e1_6_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="314.00,198.25 320.23,197.36 324.69,194.69 327.36,190.23 327.68,188.00"/>
    </edge>
    <edge id=":e1_8" function="internal">
        <lane id=":e1_8_0" index="0" disallow="pedestrian" speed="11.18" length="24.59" width="3.50" shape="314.00,198.25 321.77,199.36 327.31,202.69 330.64,208.23 331.18,212.00"/>
    </edge>
    <edge id=":e1_11" function="internal">
        <lane id=":e1_11_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="324.18,188.00 324.75,184.00"/>
        <lane id=":e1_11_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="327.68,188.00 328.25,184.00"/>
    </edge>
    <edge id=":e1_12" function="internal">
        <lane id=":e1_12_0" index="0" disallow="pedestrian" speed="11.18" length="4.04" width="3.50" shape="331.18,212.00 331.75,216.00"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_five five_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,214.00 323.00,214.00" outlineShape="337.00,216.00 323.00,216.00 322.75,213.25 322.33,212.00 337.00,212.00"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_se se_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,186.00 337.00,186.00" outlineShape="323.00,184.00 337.00,184.00 337.00,188.00 322.33,188.00 322.75,186.75"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="e1_rE rE_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="316.00,207.00 316.00,193.00" outlineShape="314.00,207.10 314.00,192.90 316.75,192.75 318.00,192.33 318.00,207.67 316.75,207.25"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="314.00,207.00 314.00,209.00 321.00,216.00 323.00,216.00 322.75,213.25 322.00,211.00 320.75,209.25 319.00,208.00 316.75,207.25"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="337.00,212.00 337.00,216.00 339.00,216.00 339.00,184.00 337.00,184.00 337.00,188.00"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="323.00,184.00 321.00,184.00 314.00,191.00 314.00,193.00 316.75,192.75 319.00,192.00 320.75,190.75 322.00,189.00 322.75,186.75"/>
    </edge>
    <edge id=":five_0" function="internal">
        <lane id=":five_0_0" index="0" disallow="pedestrian" speed="10.20" length="19.57" width="3.50" shape="328.25,350.28 327.36,343.70 324.69,339.01 320.23,336.19 318.00,335.85"/>
    </edge>
    <edge id=":five_1" function="internal">
        <lane id=":five_1_0" index="0" disallow="pedestrian" speed="12.50" length="36.38" width="3.50" shape="328.25,350.28 327.70,342.50 326.50,334.01 325.30,324.59 324.75,314.00"/>
        <lane id=":five_1_1" index="1" disallow="pedestrian" speed="12.50" length="36.38" width="3.50" shape="328.25,350.28 328.25,314.00"/>
    </edge>
    <edge id=":five_3" function="internal">
        <lane id=":five_3_0" index="0" disallow="pedestrian" speed="11.11" length="10.21" width="3.50" shape="328.25,350.28 329.63,340.64 329.87,340.23"/>
    </edge>
    <edge id=":five_4" function="internal">
        <lane id=":five_4_0" index="0" disallow="pedestrian" speed="8.36" length="4.79" width="3.50" shape="328.25,350.28 329.43,345.63"/>
    </edge>
    <edge id=":five_22" function="internal">
        <lane id=":five_22_0" index="0" disallow="pedestrian" speed="10.20" length="4.05" width="3.50" shape="318.00,335.85 314.00,335.25"/>
    </edge>
    <edge id=":five_23" function="internal">
        <lane id=":five_23_0" index="0" disallow="pedestrian" speed="11.11" length="25.32" width="3.50" shape="329.87,340.23 333.76,333.76 340.64,329.63 350.28,328.25"/>
    </edge>
    <edge id=":five_24" function="internal">
        <lane id=":five_24_0" index="0" disallow="pedestrian" speed="8.36" length="19.98" width="3.50" shape="329.43,345.63 329.92,343.73 334.15,340.02 339.76,339.65 345.58,343.10"/>
    </edge>
    <edge id=":five_5" function="internal">
        <lane id=":five_5_0" index="0" disallow="pedestrian" speed="7.55" length="15.86" width="3.50" shape="343.10,345.58 338.14,341.61 334.59,341.08 332.46,343.96 332.20,346.28"/>
    </edge>
    <edge id=":five_6" function="internal">
        <lane id=":five_6_0" index="0" disallow="pedestrian" speed="12.50" length="27.66" width="3.50" shape="343.10,345.58 337.41,341.06 330.66,337.83 322.86,335.90 318.00,335.54"/>
    </edge>
    <edge id=":five_7" function="internal">
        <lane id=":five_7_0" index="0" disallow="pedestrian" speed="12.50" length="31.77" width="3.50" shape="343.10,345.58 336.60,338.03 331.96,330.26 329.18,322.25 328.70,318.00"/>
    </edge>
    <edge id=":five_8" function="internal">
        <lane id=":five_8_0" index="0" disallow="pedestrian" speed="8.36" length="20.64" width="3.50" shape="343.10,345.58 339.65,339.76 340.02,334.15 343.73,329.92 346.28,329.27"/>
    </edge>
    <edge id=":five_25" function="internal">
        <lane id=":five_25_0" index="0" disallow="pedestrian" speed="7.55" length="4.03" width="3.50" shape="332.20,346.28 331.75,350.28"/>
    </edge>
    <edge id=":five_26" function="internal">
        <lane id=":five_26_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.50" shape="318.00,335.54 314.00,335.25"/>
    </edge>
    <edge id=":five_27" function="internal">
        <lane id=":five_27_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" width="3.50" shape="328.70,318.00 328.25,314.00"/>
    </edge>
    <edge id=":five_28" function="internal">
        <lane id=":five_28_0" index="0" disallow="pedestrian" speed="8.36" length="4.13" width="3.50" shape="346.28,329.27 350.28,328.25"/>
    </edge>
    <edge id=":five_9" function="internal">
        <lane id=":five_9_0" index="0" disallow="pedestrian" speed="7.55" length="15.86" width="3.50" shape="350.28,331.75 343.96,332.46 341.08,334.59 341.61,338.14 343.07,339.96"/>
    </edge>
    <edge id=":five_10" function="internal">
        <lane id=":five_10_0" index="0" disallow="pedestrian" speed="11.11" length="25.84" width="3.50" shape="350.28,331.75 342.17,332.91 336.38,336.38 332.91,342.17 332.32,346.28"/>
    </edge>
    <edge id=":five_11" function="internal">
        <lane id=":five_11_0" index="0" disallow="pedestrian" speed="12.50" length="36.38" width="3.50" shape="350.28,331.75 342.50,332.30 334.01,333.50 324.59,334.70 314.00,335.25"/>
        <lane id=":five_11_1" index="1" disallow="pedestrian" speed="12.50" length="36.38" width="3.50" shape="350.28,331.75 314.00,331.75"/>
    </edge>
    <edge id=":five_13" function="internal">
        <lane id=":five_13_0" index="0" disallow="pedestrian" speed="11.83" length="11.24" width="3.50" shape="350.28,331.75 340.64,330.64 339.25,329.97"/>
    </edge>
    <edge id=":five_29" function="internal">
        <lane id=":five_29_0" index="0" disallow="pedestrian" speed="7.55" length="4.03" width="3.50" shape="343.07,339.96 345.58,343.10"/>
    </edge>
    <edge id=":five_30" function="internal">
        <lane id=":five_30_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="332.32,346.28 331.75,350.28"/>
    </edge>
    <edge id=":five_31" function="internal">
        <lane id=":five_31_0" index="0" disallow="pedestrian" speed="11.83" length="20.91" width="3.50" shape="339.25,329.97 333.76,327.31 329.63,321.77 328.25,314.00"/>
    </edge>
    <edge id=":five_14" function="internal">
        <lane id=":five_14_0" index="0" disallow="pedestrian" speed="10.20" length="19.58" width="3.50" shape="335.25,314.00 336.19,320.23 339.01,324.69 343.70,327.36 346.28,327.71"/>
    </edge>
    <edge id=":five_15" function="internal">
        <lane id=":five_15_0" index="0" disallow="pedestrian" speed="12.50" length="27.64" width="3.50" shape="335.25,314.00 335.90,322.86 337.83,330.66 341.06,337.41 343.07,339.95"/>
    </edge>
    <edge id=":five_16" function="internal">
        <lane id=":five_16_0" index="0" disallow="pedestrian" speed="12.50" length="36.47" width="3.50" shape="335.25,314.00 334.70,324.59 333.50,334.01 332.30,342.50 331.75,350.28"/>
    </edge>
    <edge id=":five_17" function="internal">
        <lane id=":five_17_0" index="0" disallow="pedestrian" speed="11.18" length="6.07" width="3.50" shape="331.75,314.00 330.89,320.01"/>
    </edge>
    <edge id=":five_32" function="internal">
        <lane id=":five_32_0" index="0" disallow="pedestrian" speed="10.20" length="4.04" width="3.50" shape="346.28,327.71 350.28,328.25"/>
    </edge>
    <edge id=":five_33" function="internal">
        <lane id=":five_33_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" width="3.50" shape="343.07,339.95 345.58,343.10"/>
    </edge>
    <edge id=":five_34" function="internal">
        <lane id=":five_34_0" index="0" disallow="pedestrian" speed="11.18" length="22.55" width="3.50" shape="330.89,320.01 330.64,321.77 327.31,327.31 321.77,330.64 314.00,331.75"/>
    </edge>
    <edge id=":five_18" function="internal">
        <lane id=":five_18_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="314.00,324.75 318.70,324.08 322.06,322.06 324.08,318.70 324.18,318.00"/>
    </edge>
    <edge id=":five_19" function="internal">
        <lane id=":five_19_0" index="0" disallow="pedestrian" speed="12.50" length="36.47" width="3.50" shape="314.00,324.75 324.59,325.30 334.01,326.50 342.50,327.70 350.28,328.25"/>
    </edge>
    <edge id=":five_20" function="internal">
        <lane id=":five_20_0" index="0" disallow="pedestrian" speed="12.50" length="7.65" width="3.50" shape="314.00,328.25 321.60,329.11"/>
    </edge>
    <edge id=":five_21" function="internal">
        <lane id=":five_21_0" index="0" disallow="pedestrian" speed="11.83" length="4.95" width="3.50" shape="314.00,328.25 318.87,329.11"/>
    </edge>
    <edge id=":five_35" function="internal">
        <lane id=":five_35_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="324.18,318.00 324.75,314.00"/>
    </edge>
    <edge id=":five_36" function="internal">
        <lane id=":five_36_0" index="0" disallow="pedestrian" speed="12.50" length="28.14" width="3.50" shape="321.60,329.11 322.25,329.18 330.26,331.96 338.03,336.60 345.58,343.10"/>
    </edge>
    <edge id=":five_37" function="internal">
        <lane id=":five_37_0" index="0" disallow="pedestrian" speed="11.83" length="27.20" width="3.50" shape="318.87,329.11 321.77,329.63 327.31,333.76 330.64,340.64 331.75,350.28"/>
    </edge>
    <edge id=":five_c0" function="crossing" crossingEdges="five_y1 y1_five">
        <lane id=":five_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="333.50,348.28 326.50,348.28" outlineShape="333.50,350.28 326.50,350.28 326.16,346.28 326.50,346.28 333.50,346.28 335.98,347.12 335.19,347.56 333.97,348.83"/>
    </edge>
    <edge id=":five_c1" function="crossing" crossingEdges="five_d1 d1_five">
        <lane id=":five_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="345.40,340.45 340.45,345.40" outlineShape="346.88,341.79 341.79,346.88 340.50,346.12 338.75,346.09 337.88,346.33 339.04,343.99 343.99,339.04 346.33,337.88 346.09,338.75 346.12,340.50"/>
    </edge>
    <edge id=":five_c2" function="crossing" crossingEdges="five_x1 x1_five">
        <lane id=":five_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="348.28,326.50 348.28,333.50" outlineShape="350.28,326.50 350.28,333.50 348.83,333.97 347.56,335.19 347.12,335.98 346.28,333.50 346.28,326.50 346.28,326.16"/>
    </edge>
    <edge id=":five_c3" function="crossing" crossingEdges="five_e1 e1_five">
        <lane id=":five_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,316.00 337.00,316.00" outlineShape="323.00,314.00 337.00,314.00 337.37,317.82 337.43,318.00 322.33,318.00 322.75,316.75"/>
    </edge>
    <edge id=":five_c4" function="crossing" crossingEdges="five_n1 n1_five">
        <lane id=":five_c4_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="316.00,337.00 316.00,323.00" outlineShape="314.00,337.00 314.00,323.00 316.75,322.75 318.00,322.33 318.00,337.43 317.82,337.37"/>
    </edge>
    <edge id=":five_w0" function="walkingarea">
        <lane id=":five_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.54" width="4.00" shape="314.00,337.00 314.00,339.00 324.50,350.28 326.50,350.28 326.15,346.22 325.11,342.90 323.38,340.32 320.94,338.48 317.82,337.37"/>
    </edge>
    <edge id=":five_w1" function="walkingarea">
        <lane id=":five_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.76" width="4.00" shape="333.50,350.28 335.50,350.28 340.45,348.23 341.86,346.81 340.50,346.12 338.75,346.09 336.88,346.61 335.19,347.56 333.97,348.83"/>
    </edge>
    <edge id=":five_w2" function="walkingarea">
        <lane id=":five_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.76" width="4.00" shape="346.81,341.86 348.23,340.45 350.28,335.50 350.28,333.50 348.83,333.97 347.56,335.19 346.61,336.88 346.09,338.75 346.12,340.50"/>
    </edge>
    <edge id=":five_w3" function="walkingarea">
        <lane id=":five_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.54" width="4.00" shape="350.28,326.50 350.28,324.50 339.00,314.00 337.00,314.00 337.37,317.82 338.48,320.94 340.32,323.38 342.90,325.11 346.22,326.15"/>
    </edge>
    <edge id=":five_w4" function="walkingarea">
        <lane id=":five_w4_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="323.00,314.00 321.00,314.00 314.00,321.00 314.00,323.00 316.75,322.75 319.00,322.00 320.75,320.75 322.00,319.00 322.75,316.75"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="216.00,335.25 184.00,335.25"/>
        <lane id=":n1_0_1" index="1" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="216.00,331.75 184.00,331.75"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="11.18" length="28.63" width="3.50" shape="216.00,331.75 208.23,330.64 202.69,327.31 199.36,321.77 198.25,314.00"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="205.25,314.00 205.92,318.70 207.94,322.06 211.30,324.08 212.00,324.18"/>
        <lane id=":n1_3_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="201.75,314.00 202.64,320.23 205.31,324.69 209.77,327.36 212.00,327.68"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian" speed="11.18" length="28.63" width="3.50" shape="201.75,314.00 200.64,321.77 197.31,327.31 191.77,330.64 184.00,331.75"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="212.00,324.18 216.00,324.75"/>
        <lane id=":n1_10_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="212.00,327.68 216.00,328.25"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="184.00,324.75 188.70,324.08 192.06,322.06 194.08,318.70 194.75,314.00"/>
        <lane id=":n1_6_1" index="1" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="184.00,328.25 190.23,327.36 194.69,324.69 197.36,320.23 198.25,314.00"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" disallow="pedestrian" speed="13.89" length="32.12" width="3.50" shape="184.00,328.25 193.22,327.70 200.00,326.50 206.78,325.30 216.00,324.75"/>
        <lane id=":n1_8_1" index="1" disallow="pedestrian" speed="13.89" length="32.12" width="3.50" shape="184.00,328.25 216.00,328.25"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1_five five_n1">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="214.00,323.00 214.00,337.00" outlineShape="216.00,323.00 216.00,337.00 212.00,337.00 212.00,322.33 213.25,322.75"/>
    </edge>
    <edge id=":n1_c1" function="crossing" crossingEdges="n1_rN rN_n1">
        <lane id=":n1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="193.00,316.00 207.00,316.00" outlineShape="192.90,314.00 207.10,314.00 207.25,316.75 207.67,318.00 192.33,318.00 192.75,316.75"/>
    </edge>
    <edge id=":n1_c2" function="crossing" crossingEdges="n1_nw nw_n1">
        <lane id=":n1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="186.00,337.00 186.00,323.00" outlineShape="184.00,337.00 184.00,323.00 186.75,322.75 188.00,322.33 188.00,337.00"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="188.00,337.00 184.00,337.00 184.00,339.00 216.00,339.00 216.00,337.00 212.00,337.00"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="216.00,323.00 216.00,321.00 209.00,314.00 207.00,314.00 207.25,316.75 208.00,319.00 209.25,320.75 211.00,322.00 213.25,322.75"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="193.00,314.00 191.00,314.00 184.00,321.00 184.00,323.00 186.75,322.75 189.00,322.00 190.75,320.75 192.00,319.00 192.75,316.75"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="79.00,335.25 72.77,334.36 68.31,331.69 65.64,327.23 64.75,321.00"/>
        <lane id=":nw_0_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="79.00,331.75 74.30,331.08 70.94,329.06 68.92,325.70 68.25,321.00"/>
    </edge>
    <edge id=":nw_2" function="internal">
        <lane id=":nw_2_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="75.25,321.00 75.48,322.64 76.19,323.81 77.36,324.52 79.00,324.75"/>
        <lane id=":nw_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.52" width="3.50" shape="71.75,321.00 72.20,324.17 73.56,326.44 75.00,327.30"/>
    </edge>
    <edge id=":nw_4" function="internal">
        <lane id=":nw_4_0" index="0" disallow="pedestrian" speed="7.34" length="4.17" width="3.50" shape="75.00,327.30 75.83,327.80 79.00,328.25"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_n1 n1_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.00,323.00 77.00,337.00" outlineShape="79.00,323.00 79.00,337.00 75.00,338.64 79.00,339.00 79.00,337.00 75.00,337.00 75.00,323.00 77.00,321.00 77.06,321.61 77.22,322.11 77.50,322.50 77.89,322.78 78.39,322.94"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="63.00,321.00 61.00,321.00 61.50,326.50 63.00,331.00 65.50,334.50 69.00,337.00 73.50,338.50 79.00,339.00 79.00,337.00 74.11,336.56 70.11,335.22 67.00,333.00 64.78,329.89 63.44,325.89"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="79.00,323.00 79.00,321.00 77.00,321.00 77.06,321.61 77.22,322.11 77.50,322.50 77.89,322.78 78.39,322.94"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" disallow="pedestrian" speed="10.42" length="16.54" width="3.50" shape="230.11,205.25 226.52,205.79 223.10,207.41 219.84,210.11 216.73,213.89"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" disallow="pedestrian" speed="10.42" length="12.46" width="3.50" shape="216.73,186.11 219.84,189.89 223.10,192.59 226.11,194.01"/>
        <lane id=":rE_1_1" index="1" disallow="pedestrian" speed="10.42" length="14.08" width="3.50" shape="216.73,186.11 220.75,191.42 224.32,195.21 226.11,196.52"/>
    </edge>
    <edge id=":rE_3" function="internal">
        <lane id=":rE_3_0" index="0" disallow="pedestrian" speed="6.94" length="29.79" width="3.50" shape="216.73,186.11 220.38,193.05 221.59,200.00 220.38,206.95 216.73,213.89"/>
    </edge>
    <edge id=":rE_4" function="internal">
        <lane id=":rE_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.08" width="3.50" shape="226.11,194.01 226.52,194.21 230.11,194.75"/>
        <lane id=":rE_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.42" width="3.50" shape="226.11,196.52 227.44,197.49 230.11,198.25"/>
    </edge>
    <edge id=":rE_c0" function="crossing" crossingEdges="rE_e1 e1_rE">
        <lane id=":rE_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="228.11,193.00 228.11,207.00" outlineShape="230.11,192.90 230.11,207.10 227.99,207.22 226.11,207.82 226.11,192.18 227.99,192.78"/>
    </edge>
    <edge id=":rE_w0" function="walkingarea">
        <lane id=":rE_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="218.96,213.76 220.60,214.90 230.11,209.00 230.11,207.00 227.99,207.22 225.93,207.88 223.91,208.97 221.95,210.51 220.03,212.48"/>
    </edge>
    <edge id=":rE_w1" function="walkingarea">
        <lane id=":rE_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="230.11,193.00 230.11,191.00 220.60,185.10 218.96,186.24 220.03,187.52 221.95,189.49 223.91,191.03 225.93,192.12 227.99,192.78"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" disallow="pedestrian" speed="10.42" length="16.54" width="3.50" shape="194.75,230.11 194.21,226.52 192.59,223.10 189.89,219.84 186.11,216.73"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" disallow="pedestrian" speed="10.42" length="12.46" width="3.50" shape="213.89,216.73 210.11,219.84 207.41,223.10 205.99,226.11"/>
        <lane id=":rN_1_1" index="1" disallow="pedestrian" speed="10.42" length="14.08" width="3.50" shape="213.89,216.73 208.58,220.75 204.79,224.32 203.48,226.11"/>
    </edge>
    <edge id=":rN_3" function="internal">
        <lane id=":rN_3_0" index="0" disallow="pedestrian" speed="6.94" length="29.79" width="3.50" shape="213.89,216.73 206.95,220.38 200.00,221.59 193.05,220.38 186.11,216.73"/>
    </edge>
    <edge id=":rN_4" function="internal">
        <lane id=":rN_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.08" width="3.50" shape="205.99,226.11 205.79,226.52 205.25,230.11"/>
        <lane id=":rN_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.42" width="3.50" shape="203.48,226.11 202.51,227.44 201.75,230.11"/>
    </edge>
    <edge id=":rN_c0" function="crossing" crossingEdges="rN_n1 n1_rN">
        <lane id=":rN_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="207.00,228.11 193.00,228.11" outlineShape="207.10,230.11 192.90,230.11 192.78,227.99 192.18,226.11 207.82,226.11 207.22,227.99"/>
    </edge>
    <edge id=":rN_w0" function="walkingarea">
        <lane id=":rN_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="186.24,218.96 185.10,220.60 191.00,230.11 193.00,230.11 192.78,227.99 192.12,225.93 191.03,223.91 189.49,221.95 187.52,220.03"/>
    </edge>
    <edge id=":rN_w1" function="walkingarea">
        <lane id=":rN_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="207.00,230.11 209.00,230.11 214.90,220.60 213.76,218.96 212.48,220.03 210.51,221.95 208.97,223.91 207.88,225.93 207.22,227.99"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" disallow="pedestrian" speed="10.42" length="16.54" width="3.50" shape="205.25,169.89 205.79,173.48 207.41,176.90 210.11,180.16 213.89,183.27"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" disallow="pedestrian" speed="10.42" length="12.46" width="3.50" shape="186.11,183.27 189.89,180.16 192.59,176.90 194.01,173.89"/>
        <lane id=":rS_1_1" index="1" disallow="pedestrian" speed="10.42" length="14.08" width="3.50" shape="186.11,183.27 191.42,179.25 195.21,175.68 196.52,173.89"/>
    </edge>
    <edge id=":rS_3" function="internal">
        <lane id=":rS_3_0" index="0" disallow="pedestrian" speed="6.94" length="29.79" width="3.50" shape="186.11,183.27 193.05,179.62 200.00,178.41 206.95,179.62 213.89,183.27"/>
    </edge>
    <edge id=":rS_4" function="internal">
        <lane id=":rS_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.08" width="3.50" shape="194.01,173.89 194.21,173.48 194.75,169.89"/>
        <lane id=":rS_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.42" width="3.50" shape="196.52,173.89 197.49,172.56 198.25,169.89"/>
    </edge>
    <edge id=":rS_c0" function="crossing" crossingEdges="rS_s1 s1_rS">
        <lane id=":rS_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="193.00,171.89 207.00,171.89" outlineShape="192.90,169.89 207.10,169.89 207.22,172.01 207.82,173.89 192.18,173.89 192.78,172.01"/>
    </edge>
    <edge id=":rS_w0" function="walkingarea">
        <lane id=":rS_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="213.76,181.04 214.90,179.40 209.00,169.89 207.00,169.89 207.22,172.01 207.88,174.07 208.97,176.09 210.51,178.05 212.48,179.97"/>
    </edge>
    <edge id=":rS_w1" function="walkingarea">
        <lane id=":rS_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="193.00,169.89 191.00,169.89 185.10,179.40 186.24,181.04 187.52,179.97 189.49,178.05 191.03,176.09 192.12,174.07 192.78,172.01"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" disallow="pedestrian" speed="10.42" length="12.46" width="3.50" shape="183.27,213.89 180.16,210.11 176.90,207.41 173.89,205.99"/>
        <lane id=":rW_0_1" index="1" disallow="pedestrian" speed="10.42" length="14.08" width="3.50" shape="183.27,213.89 179.25,208.58 175.68,204.79 173.89,203.48"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" disallow="pedestrian" speed="6.94" length="29.79" width="3.50" shape="183.27,213.89 179.62,206.95 178.41,200.00 179.62,193.05 183.27,186.11"/>
    </edge>
    <edge id=":rW_4" function="internal">
        <lane id=":rW_4_0" index="0" disallow="pedestrian" speed="10.42" length="4.08" width="3.50" shape="173.89,205.99 173.48,205.79 169.89,205.25"/>
        <lane id=":rW_4_1" index="1" disallow="pedestrian" speed="10.42" length="4.42" width="3.50" shape="173.89,203.48 172.56,202.51 169.89,201.75"/>
    </edge>
    <edge id=":rW_3" function="internal">
        <lane id=":rW_3_0" index="0" disallow="pedestrian" speed="10.42" length="16.54" width="3.50" shape="169.89,194.75 173.48,194.21 176.90,192.59 180.16,189.89 183.27,186.11"/>
    </edge>
    <edge id=":rW_c0" function="crossing" crossingEdges="rW_w1 w1_rW">
        <lane id=":rW_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="171.89,207.00 171.89,193.00" outlineShape="169.89,207.10 169.89,192.90 172.01,192.78 173.89,192.18 173.89,207.82 172.01,207.22"/>
    </edge>
    <edge id=":rW_w0" function="walkingarea">
        <lane id=":rW_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="169.89,207.00 169.89,209.00 179.40,214.90 181.04,213.76 179.97,212.48 178.05,210.51 176.09,208.97 174.07,207.88 172.01,207.22"/>
    </edge>
    <edge id=":rW_w1" function="walkingarea">
        <lane id=":rW_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.48" width="4.00" shape="181.04,186.24 179.40,185.10 169.89,191.00 169.89,193.00 172.01,192.78 174.07,192.12 176.09,191.03 178.05,189.49 179.97,187.52"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="194.75,86.00 194.08,81.30 192.06,77.94 188.70,75.92 188.00,75.82"/>
        <lane id=":s1_0_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="198.25,86.00 197.36,79.77 194.69,75.31 190.23,72.64 188.00,72.32"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian" speed="11.18" length="28.63" width="3.50" shape="198.25,86.00 199.36,78.23 202.69,72.69 208.23,69.36 216.00,68.25"/>
    </edge>
    <edge id=":s1_10" function="internal">
        <lane id=":s1_10_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="188.00,75.82 184.00,75.25"/>
        <lane id=":s1_10_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="188.00,72.32 184.00,71.75"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="216.00,75.25 211.30,75.92 207.94,77.94 205.92,81.30 205.25,86.00"/>
        <lane id=":s1_3_1" index="1" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="216.00,71.75 209.77,72.64 205.31,75.31 202.64,79.77 201.75,86.00"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian" speed="13.89" length="32.12" width="3.50" shape="216.00,71.75 206.78,72.30 200.00,73.50 193.22,74.70 184.00,75.25"/>
        <lane id=":s1_5_1" index="1" disallow="pedestrian" speed="13.89" length="32.12" width="3.50" shape="216.00,71.75 184.00,71.75"/>
    </edge>
    <edge id=":s1_7" function="internal">
        <lane id=":s1_7_0" index="0" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="184.00,64.75 216.00,64.75"/>
        <lane id=":s1_7_1" index="1" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="184.00,68.25 216.00,68.25"/>
    </edge>
    <edge id=":s1_9" function="internal">
        <lane id=":s1_9_0" index="0" disallow="pedestrian" speed="11.18" length="28.63" width="3.50" shape="184.00,68.25 191.77,69.36 197.31,72.69 200.64,78.23 201.75,86.00"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1_rS rS_s1">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="207.00,84.00 193.00,84.00" outlineShape="207.10,86.00 192.90,86.00 192.75,83.25 192.33,82.00 207.67,82.00 207.25,83.25"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1_se se_s1">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="214.00,63.00 214.00,77.00" outlineShape="216.00,63.00 216.00,77.10 213.25,77.25 212.00,77.67 212.00,63.00"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="s1_sw sw_s1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="186.00,77.00 186.00,63.00" outlineShape="184.00,77.10 184.00,63.00 188.00,63.00 188.00,77.67 186.75,77.25"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="184.00,77.00 184.00,79.00 191.00,86.00 193.00,86.00 192.75,83.25 192.00,81.00 190.75,79.25 189.00,78.00 186.75,77.25"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="207.00,86.00 209.00,86.00 216.00,79.00 216.00,77.00 213.25,77.25 211.00,78.00 209.25,79.25 208.00,81.00 207.25,83.25"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="212.00,63.00 216.00,63.00 216.00,61.00 184.00,61.00 184.00,63.00 188.00,63.00"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="324.75,79.00 324.52,77.36 323.81,76.19 322.64,75.48 321.00,75.25"/>
        <lane id=":se_0_1" index="1" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="328.25,79.00 327.80,75.83 326.44,73.56 324.17,72.20 321.00,71.75"/>
    </edge>
    <edge id=":se_2" function="internal">
        <lane id=":se_2_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="321.00,64.75 327.23,65.64 331.69,68.31 334.36,72.77 335.25,79.00"/>
        <lane id=":se_2_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="321.00,68.25 325.70,68.92 329.06,70.94 331.08,74.30 331.75,79.00"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e1 e1_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,77.00 323.00,77.00" outlineShape="337.00,79.00 323.00,79.00 321.00,77.00 321.00,79.00 322.95,79.00 323.00,75.00 337.00,75.00 338.64,75.00 338.50,73.50 337.00,69.00 334.50,65.50 331.00,63.00 326.50,61.50 321.00,61.00 321.00,63.00 325.89,63.44 329.89,64.78 333.00,67.00 335.22,70.11 336.56,74.11"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="321.00,77.00 321.00,79.00 323.00,79.00 322.94,78.39 322.78,77.89 322.50,77.50 322.11,77.22 321.61,77.06"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="337.00,79.00 339.00,79.00 338.50,73.50 337.00,69.00 334.50,65.50 331.00,63.00 326.50,61.50 321.00,61.00 321.00,63.00 325.89,63.44 329.89,64.78 333.00,67.00 335.22,70.11 336.56,74.11"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="64.75,79.00 65.64,72.77 68.31,68.31 72.77,65.64 79.00,64.75"/>
        <lane id=":sw_0_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="68.25,79.00 68.92,74.30 70.94,70.94 74.30,68.92 79.00,68.25"/>
    </edge>
    <edge id=":sw_2" function="internal">
        <lane id=":sw_2_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="79.00,75.25 77.36,75.48 76.19,76.19 75.48,77.36 75.25,79.00"/>
        <lane id=":sw_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.52" width="3.50" shape="79.00,71.75 75.83,72.20 73.56,73.56 72.70,75.00"/>
    </edge>
    <edge id=":sw_4" function="internal">
        <lane id=":sw_4_0" index="0" disallow="pedestrian" speed="7.34" length="4.17" width="3.50" shape="72.70,75.00 72.20,75.83 71.75,79.00"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w1 w1_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.00,77.00 63.00,77.00" outlineShape="77.10,79.00 63.00,79.00 61.36,75.00 61.00,79.00 63.00,79.00 63.00,75.00 77.00,75.00 79.00,77.00 78.39,77.06 77.89,77.22 77.50,77.50 77.22,77.89 77.06,78.39"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="79.00,63.00 79.00,61.00 73.50,61.50 69.00,63.00 65.50,65.50 63.00,69.00 61.50,73.50 61.00,79.00 63.00,79.00 63.44,74.11 64.78,70.11 67.00,67.00 70.11,64.78 74.11,63.44"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="77.00,79.00 79.00,79.00 79.00,77.00 78.39,77.06 77.89,77.22 77.50,77.50 77.22,77.89 77.06,78.39"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="64.75,216.00 64.75,184.00"/>
        <lane id=":w1_0_1" index="1" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="68.25,216.00 68.25,184.00"/>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="11.18" length="6.07" width="3.50" shape="68.25,216.00 69.11,209.99"/>
    </edge>
    <edge id=":w1_9" function="internal">
        <lane id=":w1_9_0" index="0" disallow="pedestrian" speed="11.18" length="22.55" width="3.50" shape="69.11,209.99 69.36,208.23 72.69,202.69 78.23,199.36 86.00,198.25"/>
    </edge>
    <edge id=":w1_3" function="internal">
        <lane id=":w1_3_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="86.00,205.25 81.30,205.92 77.94,207.94 75.92,211.30 75.82,212.00"/>
        <lane id=":w1_3_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="86.00,201.75 79.77,202.64 75.31,205.31 72.64,209.77 72.32,212.00"/>
    </edge>
    <edge id=":w1_5" function="internal">
        <lane id=":w1_5_0" index="0" disallow="pedestrian" speed="11.18" length="24.59" width="3.50" shape="86.00,201.75 78.23,200.64 72.69,197.31 69.36,191.77 68.82,188.00"/>
    </edge>
    <edge id=":w1_10" function="internal">
        <lane id=":w1_10_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="75.82,212.00 75.25,216.00"/>
        <lane id=":w1_10_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="72.32,212.00 71.75,216.00"/>
    </edge>
    <edge id=":w1_11" function="internal">
        <lane id=":w1_11_0" index="0" disallow="pedestrian" speed="11.18" length="4.04" width="3.50" shape="68.82,188.00 68.25,184.00"/>
    </edge>
    <edge id=":w1_6" function="internal">
        <lane id=":w1_6_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="75.25,184.00 75.92,188.70 77.94,192.06 81.30,194.08 82.00,194.18"/>
    </edge>
    <edge id=":w1_7" function="internal">
        <lane id=":w1_7_0" index="0" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="75.25,184.00 75.25,216.00"/>
        <lane id=":w1_7_1" index="1" disallow="pedestrian" speed="13.89" length="32.00" width="3.50" shape="71.75,184.00 71.75,216.00"/>
    </edge>
    <edge id=":w1_12" function="internal">
        <lane id=":w1_12_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="82.00,194.18 86.00,194.75"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w1_nw nw_w1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.00,214.00 63.00,214.00" outlineShape="77.10,216.00 63.00,216.00 63.00,212.00 77.67,212.00 77.25,213.25"/>
    </edge>
    <edge id=":w1_c1" function="crossing" crossingEdges="w1_rW rW_w1">
        <lane id=":w1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="84.00,193.00 84.00,207.00" outlineShape="86.00,192.90 86.00,207.10 83.25,207.25 82.00,207.67 82.00,192.33 83.25,192.75"/>
    </edge>
    <edge id=":w1_c2" function="crossing" crossingEdges="w1_sw sw_w1">
        <lane id=":w1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="63.00,186.00 77.00,186.00" outlineShape="63.00,184.00 77.10,184.00 77.25,186.75 77.67,188.00 63.00,188.00"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="63.00,188.00 63.00,184.00 61.00,184.00 61.00,216.00 63.00,216.00 63.00,212.00"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="77.00,216.00 79.00,216.00 86.00,209.00 86.00,207.00 83.25,207.25 81.00,208.00 79.25,209.25 78.00,211.00 77.25,213.25"/>
    </edge>
    <edge id=":w1_w2" function="walkingarea">
        <lane id=":w1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="86.00,193.00 86.00,191.00 79.00,184.00 77.00,184.00 77.25,186.75 78.00,189.00 79.25,190.75 81.00,192.00 83.25,192.75"/>
    </edge>
    <edge id=":x1_0" function="internal">
        <lane id=":x1_0_0" index="0" disallow="pedestrian" speed="7.34" length="12.41" width="3.50" shape="454.02,328.25 457.43,328.74 459.77,330.21 461.04,332.67 461.25,336.10"/>
    </edge>
    <edge id=":x1_1" function="internal">
        <lane id=":x1_1_0" index="0" disallow="pedestrian" speed="5.49" length="6.42" width="3.50" shape="457.76,335.81 457.65,334.03 456.99,332.77 455.78,332.00 454.02,331.75"/>
    </edge>
    <edge id=":x1_c0" function="crossing" crossingEdges="x1_five five_x1">
        <lane id=":x1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="456.02,333.50 456.02,326.50" outlineShape="454.02,333.50 454.02,326.50 458.02,324.96 457.65,324.83 454.02,324.50 454.02,326.50 458.02,326.50 458.02,333.50 456.01,335.52 456.01,335.00 455.87,334.46 455.61,334.04 455.21,333.74 454.68,333.56"/>
    </edge>
    <edge id=":x1_w0" function="walkingarea">
        <lane id=":x1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.87" width="4.00" shape="462.99,336.25 464.98,336.41 464.96,332.77 464.21,329.79 462.74,327.48 460.55,325.82 457.65,324.83 454.02,324.50 454.02,326.50 456.99,326.77 459.37,327.58 461.16,328.94 462.36,330.83 462.97,333.27"/>
    </edge>
    <edge id=":x1_w1" function="walkingarea">
        <lane id=":x1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.01" width="4.00" shape="454.02,333.50 454.02,335.50 456.02,335.67 456.01,335.00 455.87,334.46 455.61,334.04 455.21,333.74 454.68,333.56"/>
    </edge>
    <edge id=":y1_0" function="internal">
        <lane id=":y1_0_0" index="0" disallow="pedestrian" speed="7.34" length="12.41" width="3.50" shape="336.10,461.25 332.67,461.04 330.21,459.77 328.74,457.43 328.25,454.02"/>
    </edge>
    <edge id=":y1_1" function="internal">
        <lane id=":y1_1_0" index="0" disallow="pedestrian" speed="5.49" length="6.42" width="3.50" shape="331.75,454.02 332.00,455.78 332.77,456.99 334.03,457.65 335.81,457.76"/>
    </edge>
    <edge id=":y1_c0" function="crossing" crossingEdges="y1_d1 d1_y1">
        <lane id=":y1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="333.67,456.18 334.25,463.16" outlineShape="335.67,456.02 336.25,462.99 332.39,464.86 332.77,464.96 336.41,464.98 336.25,462.99 332.26,463.32 331.68,456.35 333.51,454.17 333.56,454.68 333.74,455.21 334.04,455.61 334.46,455.87 335.00,456.01"/>
    </edge>
    <edge id=":y1_w0" function="walkingarea">
        <lane id=":y1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.87" width="4.00" shape="326.50,454.02 324.50,454.02 324.83,457.65 325.82,460.55 327.48,462.74 329.79,464.21 332.77,464.96 336.41,464.98 336.25,462.99 333.27,462.97 330.83,462.36 328.94,461.16 327.58,459.37 326.77,456.99"/>
    </edge>
    <edge id=":y1_w1" function="walkingarea">
        <lane id=":y1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.01" width="4.00" shape="335.67,456.02 335.50,454.02 333.50,454.02 333.56,454.68 333.74,455.21 334.04,455.61 334.46,455.87 335.00,456.01"/>
    </edge>

    <edge id="d1_five" from="d1" to="five" priority="1">
        <lane id="d1_five_0" index="0" allow="pedestrian" speed="11.11" length="130.57" width="2.00" shape="433.48,439.85 341.16,347.52"/>
        <lane id="d1_five_1" index="1" disallow="pedestrian" speed="11.11" length="130.57" width="3.50" shape="435.43,437.90 343.10,345.58"/>
    </edge>
    <edge id="d1_x1" from="d1" to="x1" priority="1">
        <lane id="d1_x1_0" index="0" allow="pedestrian" speed="11.11" length="95.58" width="2.00" shape="447.08,430.83 455.02,335.58"/>
        <lane id="d1_x1_1" index="1" disallow="pedestrian" speed="11.11" length="95.58" width="3.50" shape="449.82,431.06 457.76,335.81"/>
    </edge>
    <edge id="d1_y1" from="d1" to="y1" priority="1">
        <lane id="d1_y1_0" index="0" allow="pedestrian" speed="11.11" length="95.58" width="2.00" shape="431.58,456.05 336.33,463.99"/>
        <lane id="d1_y1_1" index="1" disallow="pedestrian" speed="11.11" length="95.58" width="3.50" shape="431.35,453.31 336.10,461.25"/>
    </edge>
    <edge id="e1_five" from="e1" to="five" priority="2">
        <lane id="e1_five_0" index="0" allow="pedestrian" speed="13.89" length="98.00" width="2.00" shape="338.00,216.00 338.00,314.00"/>
        <lane id="e1_five_1" index="1" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="335.25,216.00 335.25,314.00"/>
        <lane id="e1_five_2" index="2" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="331.75,216.00 331.75,314.00"/>
    </edge>
    <edge id="e1_rE" from="e1" to="rE" priority="3">
        <lane id="e1_rE_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="314.00,208.00 230.11,208.00"/>
        <lane id="e1_rE_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="314.00,205.25 230.11,205.25"/>
        <lane id="e1_rE_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="314.00,201.75 230.11,201.75"/>
    </edge>
    <edge id="e1_se" from="e1" to="se" priority="2">
        <lane id="e1_se_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="322.00,184.00 322.00,79.00"/>
        <lane id="e1_se_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="324.75,184.00 324.75,79.00"/>
        <lane id="e1_se_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="328.25,184.00 328.25,79.00"/>
    </edge>
    <edge id="five_d1" from="five" to="d1" priority="1">
        <lane id="five_d1_0" index="0" allow="pedestrian" speed="11.11" length="130.57" width="2.00" shape="347.52,341.16 439.85,433.48"/>
        <lane id="five_d1_1" index="1" disallow="pedestrian" speed="11.11" length="130.57" width="3.50" shape="345.58,343.10 437.90,435.43"/>
    </edge>
    <edge id="five_e1" from="five" to="e1" priority="2">
        <lane id="five_e1_0" index="0" allow="pedestrian" speed="13.89" length="98.00" width="2.00" shape="322.00,314.00 322.00,216.00"/>
        <lane id="five_e1_1" index="1" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="324.75,314.00 324.75,216.00"/>
        <lane id="five_e1_2" index="2" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="328.25,314.00 328.25,216.00"/>
    </edge>
    <edge id="five_n1" from="five" to="n1" priority="2">
        <lane id="five_n1_0" index="0" allow="pedestrian" speed="13.89" length="98.00" width="2.00" shape="314.00,338.00 216.00,338.00"/>
        <lane id="five_n1_1" index="1" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="314.00,335.25 216.00,335.25"/>
        <lane id="five_n1_2" index="2" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="314.00,331.75 216.00,331.75"/>
    </edge>
    <edge id="five_x1" from="five" to="x1" priority="1">
        <lane id="five_x1_0" index="0" allow="pedestrian" speed="11.11" length="103.74" width="2.00" shape="350.28,325.50 454.02,325.50"/>
        <lane id="five_x1_1" index="1" disallow="pedestrian" speed="11.11" length="103.74" width="3.50" shape="350.28,328.25 454.02,328.25"/>
    </edge>
    <edge id="five_y1" from="five" to="y1" priority="1">
        <lane id="five_y1_0" index="0" allow="pedestrian" speed="11.11" length="103.74" width="2.00" shape="334.50,350.28 334.50,454.02"/>
        <lane id="five_y1_1" index="1" disallow="pedestrian" speed="11.11" length="103.74" width="3.50" shape="331.75,350.28 331.75,454.02"/>
    </edge>
    <edge id="n1_five" from="n1" to="five" priority="2">
        <lane id="n1_five_0" index="0" allow="pedestrian" speed="13.89" length="98.00" width="2.00" shape="216.00,322.00 314.00,322.00"/>
        <lane id="n1_five_1" index="1" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="216.00,324.75 314.00,324.75"/>
        <lane id="n1_five_2" index="2" disallow="pedestrian" speed="13.89" length="98.00" width="3.50" shape="216.00,328.25 314.00,328.25"/>
    </edge>
    <edge id="n1_nw" from="n1" to="nw" priority="2">
        <lane id="n1_nw_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="184.00,338.00 79.00,338.00"/>
        <lane id="n1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="184.00,335.25 79.00,335.25"/>
        <lane id="n1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="184.00,331.75 79.00,331.75"/>
    </edge>
    <edge id="n1_rN" from="n1" to="rN" priority="3">
        <lane id="n1_rN_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="192.00,314.00 192.00,230.11"/>
        <lane id="n1_rN_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="194.75,314.00 194.75,230.11"/>
        <lane id="n1_rN_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="198.25,314.00 198.25,230.11"/>
    </edge>
    <edge id="nw_n1" from="nw" to="n1" priority="2">
        <lane id="nw_n1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="79.00,322.00 184.00,322.00"/>
        <lane id="nw_n1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="79.00,324.75 184.00,324.75"/>
        <lane id="nw_n1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="79.00,328.25 184.00,328.25"/>
    </edge>
    <edge id="nw_w1" from="nw" to="w1" priority="2">
        <lane id="nw_w1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="62.00,321.00 62.00,216.00"/>
        <lane id="nw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="64.75,321.00 64.75,216.00"/>
        <lane id="nw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="68.25,321.00 68.25,216.00"/>
    </edge>
    <edge id="rE_e1" from="rE" to="e1" priority="3">
        <lane id="rE_e1_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="230.11,192.00 314.00,192.00"/>
        <lane id="rE_e1_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="230.11,194.75 314.00,194.75"/>
        <lane id="rE_e1_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="230.11,198.25 314.00,198.25"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="3" shape="220.00,200.00 219.70,203.47 218.79,206.84 217.32,210.00 215.32,212.86 212.86,215.32 210.00,217.32 206.84,218.79 203.47,219.70 200.00,220.00">
        <lane id="rE_rN_0" index="0" allow="pedestrian" speed="6.94" length="5.89" width="2.00" shape="219.78,214.33 218.78,215.76 215.76,218.78 214.33,219.78"/>
        <lane id="rE_rN_1" index="1" disallow="pedestrian" speed="6.94" length="5.89" width="3.50" shape="216.73,213.89 216.67,213.99 213.99,216.67 213.89,216.73"/>
    </edge>
    <edge id="rN_n1" from="rN" to="n1" priority="3">
        <lane id="rN_n1_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="208.00,230.11 208.00,314.00"/>
        <lane id="rN_n1_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="205.25,230.11 205.25,314.00"/>
        <lane id="rN_n1_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="201.75,230.11 201.75,314.00"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="3" shape="200.00,220.00 196.53,219.70 193.16,218.79 190.00,217.32 187.14,215.32 184.68,212.86 182.68,210.00 181.21,206.84 180.30,203.47 180.00,200.00">
        <lane id="rN_rW_0" index="0" allow="pedestrian" speed="6.94" length="5.89" width="2.00" shape="185.67,219.78 184.24,218.78 181.22,215.76 180.22,214.33"/>
        <lane id="rN_rW_1" index="1" disallow="pedestrian" speed="6.94" length="5.89" width="3.50" shape="186.11,216.73 186.01,216.67 183.33,213.99 183.27,213.89"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="3" shape="200.00,180.00 203.47,180.30 206.84,181.21 210.00,182.68 212.86,184.68 215.32,187.14 217.32,190.00 218.79,193.16 219.70,196.53 220.00,200.00">
        <lane id="rS_rE_0" index="0" allow="pedestrian" speed="6.94" length="5.89" width="2.00" shape="214.33,180.22 215.76,181.22 218.78,184.24 219.78,185.67"/>
        <lane id="rS_rE_1" index="1" disallow="pedestrian" speed="6.94" length="5.89" width="3.50" shape="213.89,183.27 213.99,183.33 216.67,186.01 216.73,186.11"/>
    </edge>
    <edge id="rS_s1" from="rS" to="s1" priority="3">
        <lane id="rS_s1_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="192.00,169.89 192.00,86.00"/>
        <lane id="rS_s1_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="194.75,169.89 194.75,86.00"/>
        <lane id="rS_s1_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="198.25,169.89 198.25,86.00"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="3" shape="180.00,200.00 180.30,196.53 181.21,193.16 182.68,190.00 184.68,187.14 187.14,184.68 190.00,182.68 193.16,181.21 196.53,180.30 200.00,180.00">
        <lane id="rW_rS_0" index="0" allow="pedestrian" speed="6.94" length="5.89" width="2.00" shape="180.22,185.67 181.22,184.24 184.24,181.22 185.67,180.22"/>
        <lane id="rW_rS_1" index="1" disallow="pedestrian" speed="6.94" length="5.89" width="3.50" shape="183.27,186.11 183.33,186.01 186.01,183.33 186.11,183.27"/>
    </edge>
    <edge id="rW_w1" from="rW" to="w1" priority="3">
        <lane id="rW_w1_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="169.89,208.00 86.00,208.00"/>
        <lane id="rW_w1_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="169.89,205.25 86.00,205.25"/>
        <lane id="rW_w1_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="169.89,201.75 86.00,201.75"/>
    </edge>
    <edge id="s1_rS" from="s1" to="rS" priority="3">
        <lane id="s1_rS_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="208.00,86.00 208.00,169.89"/>
        <lane id="s1_rS_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="205.25,86.00 205.25,169.89"/>
        <lane id="s1_rS_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="201.75,86.00 201.75,169.89"/>
    </edge>
    <edge id="s1_se" from="s1" to="se" priority="2">
        <lane id="s1_se_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="216.00,62.00 321.00,62.00"/>
        <lane id="s1_se_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="216.00,64.75 321.00,64.75"/>
        <lane id="s1_se_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="216.00,68.25 321.00,68.25"/>
    </edge>
    <edge id="s1_sw" from="s1" to="sw" priority="2">
        <lane id="s1_sw_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="184.00,78.00 79.00,78.00"/>
        <lane id="s1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="184.00,75.25 79.00,75.25"/>
        <lane id="s1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="184.00,71.75 79.00,71.75"/>
    </edge>
    <edge id="se_e1" from="se" to="e1" priority="2">
        <lane id="se_e1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="338.00,79.00 338.00,184.00"/>
        <lane id="se_e1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="335.25,79.00 335.25,184.00"/>
        <lane id="se_e1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="331.75,79.00 331.75,184.00"/>
    </edge>
    <edge id="se_s1" from="se" to="s1" priority="2">
        <lane id="se_s1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="321.00,78.00 216.00,78.00"/>
        <lane id="se_s1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="321.00,75.25 216.00,75.25"/>
        <lane id="se_s1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="321.00,71.75 216.00,71.75"/>
    </edge>
    <edge id="sw_s1" from="sw" to="s1" priority="2">
        <lane id="sw_s1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="79.00,62.00 184.00,62.00"/>
        <lane id="sw_s1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="79.00,64.75 184.00,64.75"/>
        <lane id="sw_s1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="79.00,68.25 184.00,68.25"/>
    </edge>
    <edge id="sw_w1" from="sw" to="w1" priority="2">
        <lane id="sw_w1_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="78.00,79.00 78.00,184.00"/>
        <lane id="sw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="75.25,79.00 75.25,184.00"/>
        <lane id="sw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="71.75,79.00 71.75,184.00"/>
    </edge>
    <edge id="w1_nw" from="w1" to="nw" priority="2">
        <lane id="w1_nw_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="78.00,216.00 78.00,321.00"/>
        <lane id="w1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="75.25,216.00 75.25,321.00"/>
        <lane id="w1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="71.75,216.00 71.75,321.00"/>
    </edge>
    <edge id="w1_rW" from="w1" to="rW" priority="3">
        <lane id="w1_rW_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="86.00,192.00 169.89,192.00"/>
        <lane id="w1_rW_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="86.00,194.75 169.89,194.75"/>
        <lane id="w1_rW_2" index="2" disallow="pedestrian" speed="13.89" length="83.89" width="3.50" shape="86.00,198.25 169.89,198.25"/>
    </edge>
    <edge id="w1_sw" from="w1" to="sw" priority="2">
        <lane id="w1_sw_0" index="0" allow="pedestrian" speed="13.89" length="105.00" width="2.00" shape="62.00,184.00 62.00,79.00"/>
        <lane id="w1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="64.75,184.00 64.75,79.00"/>
        <lane id="w1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="105.00" width="3.50" shape="68.25,184.00 68.25,79.00"/>
    </edge>
    <edge id="x1_d1" from="x1" to="d1" priority="1">
        <lane id="x1_d1_0" index="0" allow="pedestrian" speed="11.11" length="95.58" width="2.00" shape="463.99,336.33 456.05,431.58"/>
        <lane id="x1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="95.58" width="3.50" shape="461.25,336.10 453.31,431.35"/>
    </edge>
    <edge id="x1_five" from="x1" to="five" priority="1">
        <lane id="x1_five_0" index="0" allow="pedestrian" speed="11.11" length="103.74" width="2.00" shape="454.02,334.50 350.28,334.50"/>
        <lane id="x1_five_1" index="1" disallow="pedestrian" speed="11.11" length="103.74" width="3.50" shape="454.02,331.75 350.28,331.75"/>
    </edge>
    <edge id="y1_d1" from="y1" to="d1" priority="1">
        <lane id="y1_d1_0" index="0" allow="pedestrian" speed="11.11" length="95.58" width="2.00" shape="335.58,455.02 430.83,447.08"/>
        <lane id="y1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="95.58" width="3.50" shape="335.81,457.76 431.06,449.82"/>
    </edge>
    <edge id="y1_five" from="y1" to="five" priority="1">
        <lane id="y1_five_0" index="0" allow="pedestrian" speed="11.11" length="103.74" width="2.00" shape="325.50,454.02 325.50,350.28"/>
        <lane id="y1_five_1" index="1" disallow="pedestrian" speed="11.11" length="103.74" width="3.50" shape="328.25,454.02 328.25,350.28"/>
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
        <phase duration="13" state="rrrrrrrrrGGGGgrrrrgGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrGGGGgrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyygrrrryyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrrrGrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrryrrrrrryyrrrrr"/>
        <phase duration="13" state="rrrrrgGGgrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrrrrrrrrrrr"/>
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

    <junction id="d1" type="priority" x="450.00" y="450.00" incLanes="x1_d1_0 x1_d1_1 five_d1_0 five_d1_1 y1_d1_0 y1_d1_1 :d1_w1_0 :d1_w2_0 :d1_w0_0" intLanes=":d1_0_0 :d1_6_0 :d1_2_0 :d1_3_0 :d1_7_0 :d1_8_0 :d1_c0_0 :d1_c1_0 :d1_c2_0" shape="457.05,431.66 446.09,430.75 445.77,432.74 445.21,434.08 444.41,434.74 443.37,434.75 442.08,434.09 440.55,432.78 432.78,440.55 434.09,442.08 434.75,443.37 434.74,444.41 434.08,445.21 432.74,445.77 430.75,446.09 431.66,457.05 438.88,455.80 444.90,453.36 449.72,449.72 453.36,444.90 455.80,438.88" radius="7.00">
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
    <junction id="e1" type="traffic_light" x="330.00" y="200.00" incLanes="five_e1_0 five_e1_1 five_e1_2 se_e1_0 se_e1_1 se_e1_2 rE_e1_0 rE_e1_1 rE_e1_2 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_9_0 :e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_10_0 :e1_11_0 :e1_11_1 :e1_12_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="321.00,216.00 339.00,216.00 339.00,184.00 321.00,184.00 320.81,186.14 320.22,187.89 319.25,189.25 317.89,190.22 316.14,190.81 314.00,191.00 314.00,209.00 316.14,209.19 317.89,209.78 319.25,210.75 320.22,212.11 320.81,213.86" radius="7.00">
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
    <junction id="five" type="traffic_light" x="330.00" y="330.00" incLanes="y1_five_0 y1_five_1 d1_five_0 d1_five_1 x1_five_0 x1_five_1 e1_five_0 e1_five_1 e1_five_2 n1_five_0 n1_five_1 n1_five_2 :five_w1_0 :five_w2_0 :five_w3_0 :five_w4_0 :five_w0_0" intLanes=":five_22_0 :five_1_0 :five_1_1 :five_23_0 :five_24_0 :five_25_0 :five_26_0 :five_27_0 :five_28_0 :five_29_0 :five_30_0 :five_11_0 :five_11_1 :five_31_0 :five_32_0 :five_33_0 :five_16_0 :five_34_0 :five_35_0 :five_19_0 :five_36_0 :five_37_0 :five_c0_0 :five_c1_0 :five_c2_0 :five_c3_0 :five_c4_0" shape="324.50,350.28 335.50,350.28 335.64,348.28 336.05,346.94 336.74,346.27 337.70,346.26 338.94,346.91 340.45,348.23 348.23,340.45 346.91,338.94 346.26,337.70 346.27,336.74 346.94,336.05 348.28,335.64 350.28,335.50 350.28,324.50 346.83,324.21 344.01,323.33 341.82,321.88 340.25,319.83 339.31,317.21 339.00,314.00 321.00,314.00 320.81,316.14 320.22,317.89 319.25,319.25 317.89,320.22 316.14,320.81 314.00,321.00 314.00,339.00 317.21,339.31 319.83,340.25 321.88,341.82 323.33,344.01 324.21,346.83" radius="7.00">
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
    <junction id="n1" type="priority" x="200.00" y="330.00" incLanes="five_n1_0 five_n1_1 five_n1_2 rN_n1_0 rN_n1_1 rN_n1_2 nw_n1_0 nw_n1_1 nw_n1_2 :n1_w1_0 :n1_w2_0 :n1_w0_0" intLanes=":n1_0_0 :n1_0_1 :n1_2_0 :n1_10_0 :n1_10_1 :n1_5_0 :n1_6_0 :n1_6_1 :n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0 :n1_c2_0" shape="216.00,339.00 216.00,321.00 213.86,320.81 212.11,320.22 210.75,319.25 209.78,317.89 209.19,316.14 209.00,314.00 191.00,314.00 190.81,316.14 190.22,317.89 189.25,319.25 187.89,320.22 186.14,320.81 184.00,321.00 184.00,339.00" radius="7.00">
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
    <junction id="nw" type="priority" x="70.00" y="330.00" incLanes="n1_nw_0 n1_nw_1 n1_nw_2 w1_nw_0 w1_nw_1 w1_nw_2 :nw_w1_0" intLanes=":nw_0_0 :nw_0_1 :nw_2_0 :nw_4_0 :nw_c0_0" shape="79.00,339.00 79.00,321.00 61.00,321.00 61.50,326.50 63.00,331.00 65.50,334.50 69.00,337.00 73.50,338.50" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="rE" type="priority" x="220.00" y="200.00" incLanes="e1_rE_0 e1_rE_1 e1_rE_2 rS_rE_0 rS_rE_1 :rE_w1_0" intLanes=":rE_0_0 :rE_4_0 :rE_4_1 :rE_3_0 :rE_c0_0" shape="230.11,209.00 230.11,191.00 226.69,190.39 225.12,189.63 223.62,188.56 222.22,187.19 220.89,185.51 214.59,186.41 218.37,190.94 220.63,195.47 221.39,200.00 220.63,204.53 218.37,209.06 214.59,213.59 220.89,214.49 222.22,212.81 223.62,211.44 225.12,210.37 226.69,209.61 228.36,209.15" radius="6.26">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="200.00" y="220.00" incLanes="n1_rN_0 n1_rN_1 n1_rN_2 rE_rN_0 rE_rN_1 :rN_w1_0" intLanes=":rN_0_0 :rN_4_0 :rN_4_1 :rN_3_0 :rN_c0_0" shape="191.00,230.11 209.00,230.11 209.61,226.69 210.37,225.12 211.44,223.62 212.81,222.22 214.49,220.89 213.59,214.59 209.06,218.37 204.53,220.63 200.00,221.39 195.47,220.63 190.94,218.37 186.41,214.59 185.51,220.89 187.19,222.22 188.56,223.62 189.63,225.12 190.39,226.69 190.85,228.36" radius="6.26">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="200.00" y="180.00" incLanes="s1_rS_0 s1_rS_1 s1_rS_2 rW_rS_0 rW_rS_1 :rS_w1_0" intLanes=":rS_0_0 :rS_4_0 :rS_4_1 :rS_3_0 :rS_c0_0" shape="213.59,185.41 214.49,179.11 212.81,177.78 211.44,176.38 210.37,174.88 209.61,173.31 209.15,171.64 209.00,169.89 191.00,169.89 190.39,173.31 189.63,174.88 188.56,176.38 187.19,177.78 185.51,179.11 186.41,185.41 190.94,181.63 195.47,179.37 200.00,178.61 204.53,179.37 209.06,181.63" radius="6.26">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="180.00" y="200.00" incLanes="rN_rW_0 rN_rW_1 w1_rW_0 w1_rW_1 w1_rW_2 :rW_w0_0" intLanes=":rW_4_0 :rW_4_1 :rW_2_0 :rW_3_0 :rW_c0_0" shape="179.11,214.49 185.41,213.59 181.63,209.06 179.37,204.53 178.61,200.00 179.37,195.47 181.63,190.94 185.41,186.41 179.11,185.51 177.78,187.19 176.38,188.56 174.88,189.63 173.31,190.39 171.64,190.85 169.89,191.00 169.89,209.00 173.31,209.61 174.88,210.37 176.38,211.44 177.78,212.81" radius="6.26">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="10100" foes="10100" cont="0"/>
        <request index="4" response="00000" foes="01011" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="200.00" y="70.00" incLanes="rS_s1_0 rS_s1_1 rS_s1_2 se_s1_0 se_s1_1 se_s1_2 sw_s1_0 sw_s1_1 sw_s1_2 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_10_0 :s1_10_1 :s1_2_0 :s1_3_0 :s1_3_1 :s1_5_0 :s1_5_1 :s1_7_0 :s1_7_1 :s1_9_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="191.00,86.00 209.00,86.00 209.19,83.86 209.78,82.11 210.75,80.75 212.11,79.78 213.86,79.19 216.00,79.00 216.00,61.00 184.00,61.00 184.00,79.00 186.14,79.19 187.89,79.78 189.25,80.75 190.22,82.11 190.81,83.86" radius="7.00">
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
    <junction id="se" type="priority" x="330.00" y="70.00" incLanes="e1_se_0 e1_se_1 e1_se_2 s1_se_0 s1_se_1 s1_se_2 :se_w1_0" intLanes=":se_0_0 :se_0_1 :se_2_0 :se_2_1 :se_c0_0" shape="321.00,79.00 339.00,79.00 338.50,73.50 337.00,69.00 334.50,65.50 331.00,63.00 326.50,61.50 321.00,61.00" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="70.00" y="70.00" incLanes="w1_sw_0 w1_sw_1 w1_sw_2 s1_sw_0 s1_sw_1 s1_sw_2 :sw_w1_0" intLanes=":sw_0_0 :sw_0_1 :sw_2_0 :sw_4_0 :sw_c0_0" shape="61.00,79.00 79.00,79.00 79.00,61.00 73.50,61.50 69.00,63.00 65.50,65.50 63.00,69.00 61.50,73.50" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="w1" type="traffic_light" x="70.00" y="200.00" incLanes="nw_w1_0 nw_w1_1 nw_w1_2 rW_w1_0 rW_w1_1 rW_w1_2 sw_w1_0 sw_w1_1 sw_w1_2 :w1_w1_0 :w1_w2_0 :w1_w0_0" intLanes=":w1_0_0 :w1_0_1 :w1_9_0 :w1_10_0 :w1_10_1 :w1_11_0 :w1_12_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0 :w1_c2_0" shape="61.00,216.00 79.00,216.00 79.19,213.86 79.78,212.11 80.75,210.75 82.11,209.78 83.86,209.19 86.00,209.00 86.00,191.00 83.86,190.81 82.11,190.22 80.75,189.25 79.78,187.89 79.19,186.14 79.00,184.00 61.00,184.00" radius="7.00">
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
    <junction id="x1" type="priority" x="460.00" y="330.00" incLanes="five_x1_0 five_x1_1 d1_x1_0 d1_x1_1 :x1_w1_0" intLanes=":x1_0_0 :x1_1_0 :x1_c0_0" shape="454.02,324.50 454.02,335.50 464.98,336.41 464.96,332.77 464.21,329.79 462.74,327.48 460.55,325.82 457.65,324.83" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="y1" type="priority" x="330.00" y="460.00" incLanes="d1_y1_0 d1_y1_1 five_y1_0 five_y1_1 :y1_w1_0" intLanes=":y1_0_0 :y1_1_0 :y1_c0_0" shape="336.41,464.98 335.50,454.02 324.50,454.02 324.83,457.65 325.82,460.55 327.48,462.74 329.79,464.21 332.77,464.96" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":d1_6_0" type="internal" x="451.20" y="437.88" incLanes=":d1_1_0 y1_d1_1" intLanes=":d1_3_0 :d1_4_0 :d1_5_0 :d1_c0_0 :d1_c1_0"/>
    <junction id=":d1_7_0" type="internal" x="437.92" y="441.07" incLanes=":d1_4_0" intLanes=":d1_1_0 :d1_c1_0 :d1_c2_0"/>
    <junction id=":d1_8_0" type="internal" x="448.94" y="435.00" incLanes=":d1_5_0" intLanes=":d1_1_0 :d1_2_0 :d1_3_0 :d1_c0_0 :d1_c2_0"/>
    <junction id=":e1_9_0" type="internal" x="318.00" y="205.82" incLanes=":e1_0_0" intLanes=":e1_c0_0 :e1_c2_0"/>
    <junction id=":e1_10_0" type="internal" x="330.89" y="190.01" incLanes=":e1_5_0 five_e1_1 five_e1_2" intLanes=":e1_1_0 :e1_1_1 :e1_8_0 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_0" type="internal" x="324.18" y="188.00" incLanes=":e1_6_0" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_1" type="internal" x="327.68" y="188.00" incLanes=":e1_6_1" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_12_0" type="internal" x="331.18" y="212.00" incLanes=":e1_8_0" intLanes=":e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_5_0 :e1_c0_0 :e1_c2_0"/>
    <junction id=":five_22_0" type="internal" x="318.00" y="335.85" incLanes=":five_0_0" intLanes=":five_6_0 :five_11_0 :five_11_1 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":five_23_0" type="internal" x="329.87" y="340.23" incLanes=":five_3_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_16_0 :five_19_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_24_0" type="internal" x="329.43" y="345.63" incLanes=":five_4_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_25_0" type="internal" x="332.20" y="346.28" incLanes=":five_5_0" intLanes=":five_10_0 :five_16_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_26_0" type="internal" x="318.00" y="335.54" incLanes=":five_6_0" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_21_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_27_0" type="internal" x="328.70" y="318.00" incLanes=":five_7_0" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_28_0" type="internal" x="346.28" y="329.27" incLanes=":five_8_0" intLanes=":five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_19_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_29_0" type="internal" x="343.07" y="339.96" incLanes=":five_9_0" intLanes=":five_4_0 :five_15_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_30_0" type="internal" x="332.32" y="346.28" incLanes=":five_10_0" intLanes=":five_4_0 :five_5_0 :five_6_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_31_0" type="internal" x="339.25" y="329.97" incLanes=":five_13_0 n1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_32_0" type="internal" x="346.28" y="327.71" incLanes=":five_14_0" intLanes=":five_3_0 :five_8_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_33_0" type="internal" x="343.07" y="339.95" incLanes=":five_15_0" intLanes=":five_3_0 :five_4_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_34_0" type="internal" x="330.89" y="320.01" incLanes=":five_17_0 y1_five_1" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_6_0 :five_7_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_21_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_35_0" type="internal" x="324.18" y="318.00" incLanes=":five_18_0" intLanes=":five_1_0 :five_1_1 :five_7_0 :five_13_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_36_0" type="internal" x="321.60" y="329.11" incLanes=":five_20_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_15_0 :five_16_0 :five_17_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_37_0" type="internal" x="318.87" y="329.11" incLanes=":five_21_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_5_0 :five_6_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":n1_10_0" type="internal" x="212.00" y="324.18" incLanes=":n1_3_0" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":n1_10_1" type="internal" x="212.00" y="327.68" incLanes=":n1_3_1" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":nw_4_0" type="internal" x="75.00" y="327.30" incLanes=":nw_2_1" intLanes=":nw_c0_0"/>
    <junction id=":rE_4_0" type="internal" x="226.11" y="194.01" incLanes=":rE_1_0" intLanes=":rE_c0_0"/>
    <junction id=":rE_4_1" type="internal" x="226.11" y="196.52" incLanes=":rE_1_1" intLanes=":rE_c0_0"/>
    <junction id=":rN_4_0" type="internal" x="205.99" y="226.11" incLanes=":rN_1_0" intLanes=":rN_c0_0"/>
    <junction id=":rN_4_1" type="internal" x="203.48" y="226.11" incLanes=":rN_1_1" intLanes=":rN_c0_0"/>
    <junction id=":rS_4_0" type="internal" x="194.01" y="173.89" incLanes=":rS_1_0" intLanes=":rS_c0_0"/>
    <junction id=":rS_4_1" type="internal" x="196.52" y="173.89" incLanes=":rS_1_1" intLanes=":rS_c0_0"/>
    <junction id=":rW_4_0" type="internal" x="173.89" y="205.99" incLanes=":rW_0_0" intLanes=":rW_c0_0"/>
    <junction id=":rW_4_1" type="internal" x="173.89" y="203.48" incLanes=":rW_0_1" intLanes=":rW_c0_0"/>
    <junction id=":s1_10_0" type="internal" x="188.00" y="75.82" incLanes=":s1_0_0" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":s1_10_1" type="internal" x="188.00" y="72.32" incLanes=":s1_0_1" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":sw_4_0" type="internal" x="72.70" y="75.00" incLanes=":sw_2_1" intLanes=":sw_c0_0"/>
    <junction id=":w1_9_0" type="internal" x="69.11" y="209.99" incLanes=":w1_2_0 sw_w1_1 sw_w1_2" intLanes=":w1_5_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_0" type="internal" x="75.82" y="212.00" incLanes=":w1_3_0" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_1" type="internal" x="72.32" y="212.00" incLanes=":w1_3_1" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_11_0" type="internal" x="68.82" y="188.00" incLanes=":w1_5_0" intLanes=":w1_0_0 :w1_0_1 :w1_2_0 :w1_7_0 :w1_7_1 :w1_c1_0 :w1_c2_0"/>
    <junction id=":w1_12_0" type="internal" x="82.00" y="194.18" incLanes=":w1_6_0" intLanes=":w1_c1_0 :w1_c2_0"/>

    <connection from="d1_five" to="five_y1" fromLane="1" toLane="1" via=":five_5_0" tl="five" linkIndex="5" dir="r" state="o"/>
    <connection from="d1_five" to="five_n1" fromLane="1" toLane="1" via=":five_6_0" tl="five" linkIndex="6" dir="R" state="o"/>
    <connection from="d1_five" to="five_e1" fromLane="1" toLane="2" via=":five_7_0" tl="five" linkIndex="7" dir="L" state="o"/>
    <connection from="d1_five" to="five_x1" fromLane="1" toLane="1" via=":five_8_0" tl="five" linkIndex="8" dir="l" state="o"/>
    <connection from="d1_x1" to="x1_five" fromLane="1" toLane="1" via=":x1_1_0" dir="r" state="m"/>
    <connection from="d1_y1" to="y1_five" fromLane="1" toLane="1" via=":y1_0_0" dir="l" state="M"/>
    <connection from="e1_five" to="five_x1" fromLane="1" toLane="1" via=":five_14_0" tl="five" linkIndex="14" dir="r" state="o"/>
    <connection from="e1_five" to="five_d1" fromLane="1" toLane="1" via=":five_15_0" tl="five" linkIndex="15" dir="R" state="o"/>
    <connection from="e1_five" to="five_y1" fromLane="1" toLane="1" via=":five_16_0" tl="five" linkIndex="16" dir="s" state="o"/>
    <connection from="e1_five" to="five_n1" fromLane="2" toLane="2" via=":five_17_0" tl="five" linkIndex="17" dir="l" state="o"/>
    <connection from="e1_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e1_se" to="se_s1" fromLane="1" toLane="1" via=":se_0_0" dir="r" state="M"/>
    <connection from="e1_se" to="se_s1" fromLane="2" toLane="2" via=":se_0_1" dir="r" state="M"/>
    <connection from="five_d1" to="d1_x1" fromLane="1" toLane="1" via=":d1_2_0" dir="r" state="m"/>
    <connection from="five_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_3_0" dir="l" state="m"/>
    <connection from="five_e1" to="e1_rE" fromLane="1" toLane="1" via=":e1_0_0" tl="e1" linkIndex="0" dir="r" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_1_0" tl="e1" linkIndex="1" dir="s" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_1_1" tl="e1" linkIndex="2" dir="s" state="o"/>
    <connection from="five_n1" to="n1_nw" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="m"/>
    <connection from="five_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_0_1" dir="s" state="m"/>
    <connection from="five_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_2_0" dir="l" state="m"/>
    <connection from="five_x1" to="x1_d1" fromLane="1" toLane="1" via=":x1_0_0" dir="l" state="M"/>
    <connection from="five_y1" to="y1_d1" fromLane="1" toLane="1" via=":y1_1_0" dir="r" state="m"/>
    <connection from="n1_five" to="five_e1" fromLane="1" toLane="1" via=":five_18_0" tl="five" linkIndex="18" dir="r" state="o"/>
    <connection from="n1_five" to="five_x1" fromLane="1" toLane="1" via=":five_19_0" tl="five" linkIndex="19" dir="s" state="o"/>
    <connection from="n1_five" to="five_d1" fromLane="2" toLane="1" via=":five_20_0" tl="five" linkIndex="20" dir="L" state="o"/>
    <connection from="n1_five" to="five_y1" fromLane="2" toLane="1" via=":five_21_0" tl="five" linkIndex="21" dir="l" state="o"/>
    <connection from="n1_nw" to="nw_w1" fromLane="1" toLane="1" via=":nw_0_0" dir="l" state="M"/>
    <connection from="n1_nw" to="nw_w1" fromLane="2" toLane="2" via=":nw_0_1" dir="l" state="M"/>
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
    <connection from="s1_se" to="se_e1" fromLane="1" toLane="1" via=":se_2_0" dir="l" state="m"/>
    <connection from="s1_se" to="se_e1" fromLane="2" toLane="2" via=":se_2_1" dir="l" state="m"/>
    <connection from="s1_sw" to="sw_w1" fromLane="1" toLane="1" via=":sw_2_0" dir="r" state="m"/>
    <connection from="s1_sw" to="sw_w1" fromLane="2" toLane="2" via=":sw_2_1" dir="r" state="m"/>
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
    <connection from="w1_nw" to="nw_n1" fromLane="1" toLane="1" via=":nw_2_0" dir="r" state="m"/>
    <connection from="w1_nw" to="nw_n1" fromLane="2" toLane="2" via=":nw_2_1" dir="r" state="m"/>
    <connection from="w1_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="w1_sw" to="sw_s1" fromLane="1" toLane="1" via=":sw_0_0" dir="l" state="M"/>
    <connection from="w1_sw" to="sw_s1" fromLane="2" toLane="2" via=":sw_0_1" dir="l" state="M"/>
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
    <connection from=":nw_0" to="nw_w1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nw_0" to="nw_w1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":nw_2" to="nw_n1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nw_2" to="nw_n1" fromLane="1" toLane="2" via=":nw_4_0" dir="r" state="m"/>
    <connection from=":nw_4" to="nw_n1" fromLane="0" toLane="2" dir="r" state="m"/>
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
    <connection from=":se_0" to="se_s1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":se_0" to="se_s1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":se_2" to="se_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":se_2" to="se_e1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":sw_2" to="sw_w1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":sw_2" to="sw_w1" fromLane="1" toLane="2" via=":sw_4_0" dir="r" state="m"/>
    <connection from=":sw_4" to="sw_w1" fromLane="0" toLane="2" dir="r" state="m"/>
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
    <connection from=":x1_0" to="x1_d1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":x1_1" to="x1_five" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":y1_0" to="y1_five" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":y1_1" to="y1_d1" fromLane="0" toLane="1" dir="r" state="M"/>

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
    <connection from=":sw_w0" to="sw_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":x1_w0" to="x1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_x1" to=":x1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_w1" to=":x1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x1_w1" to="x1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_x1" to=":x1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_c0" to=":y1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_w0" to="y1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_y1" to=":y1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_w1" to=":y1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":y1_w1" to="y1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_y1" to=":y1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
