; task: put a clean pan in sinkbasin
(define (problem plan_random_321)
(:domain alfred)
(:objects
agent1 - agent
BasketBall - object
Pan - object
SaltShaker - object
TissueBox - object
BasketBallType - otype
PanType - otype
SaltShakerType - otype
TissueBoxType - otype
BedType - rtype
DrawerType - rtype
FridgeType - rtype
MicrowaveType - rtype
SinkBasinType - rtype
TVStandType - rtype
ToiletType - rtype
ToiletPaperHangerType - rtype
TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
SaltShaker_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toilet_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_0_bar_0_bar_30 - location
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_2_bar_1_bar_45 - location
loc_bar_8_bar_2_bar_1_bar_45 - location
loc_bar_9_bar_2_bar_1_bar_45 - location
)
(:init
(= (total-cost) 0)
(canContain BedType BasketBallType)
(canContain DrawerType SaltShakerType)
(canContain DrawerType TissueBoxType)
(canContain FridgeType PanType)
(canContain SinkBasinType PanType)
(canContain TVStandType TissueBoxType)
(canContain ToiletType TissueBoxType)
(receptacleType TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TVStandType)
(receptacleType ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Toilet_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletType)
(receptacleType Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(objectType TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TissueBoxType)
(objectType SaltShaker_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SaltShakerType)
(objectType BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BasketBallType)
(objectType Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PanType)
(isReceptacleObject Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_12_bar_0_bar_0_bar_30)
(pickupable TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable SaltShaker_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle SaltShaker_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Toilet_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_11_bar_2_bar_1_bar_45)
(objectAtLocation TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation SaltShaker_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (cleanable ?o)
                            (objectType ?o PanType)
                            (receptacleType ?r SinkBasinType)
                            (isClean ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    