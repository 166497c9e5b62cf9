; task: find two butterknife and put them in toiletpaperhanger
(define (problem plan_random_130)
(:domain alfred)
(:objects
agent1 - agent
BaseballBat - object
BasketBall - object
ButterKnife - object
Kettle - object
KeyChain - object
Knife - object
Newspaper - object
Potato - object
RemoteControl - object
TeddyBear - object
Tomato - object
BaseballBatType - otype
BasketBallType - otype
ButterKnifeType - otype
KettleType - otype
KeyChainType - otype
KnifeType - otype
NewspaperType - otype
PotatoType - otype
RemoteControlType - otype
TeddyBearType - otype
TomatoType - otype
BedType - rtype
CounterTopType - rtype
DeskType - rtype
DiningTableType - rtype
DresserType - rtype
FridgeType - rtype
GarbageCanType - rtype
HandTowelHolderType - rtype
MicrowaveType - rtype
SafeType - rtype
SideTableType - rtype
SinkBasinType - rtype
StoveBurnerType - rtype
TVStandType - rtype
ToasterType - rtype
ToiletType - rtype
ToiletPaperHangerType - rtype
Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
BaseballBat_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_2_bar_1_bar_45 - location
loc_bar_13_bar_2_bar_1_bar_45 - location
loc_bar_14_bar_2_bar_1_bar_45 - location
loc_bar_15_bar_2_bar_1_bar_45 - location
loc_bar_16_bar_2_bar_1_bar_45 - location
loc_bar_17_bar_0_bar_0_bar_30 - location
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
(canContain BedType BaseballBatType)
(canContain BedType BasketBallType)
(canContain BedType NewspaperType)
(canContain CounterTopType BaseballBatType)
(canContain CounterTopType BasketBallType)
(canContain CounterTopType ButterKnifeType)
(canContain CounterTopType KettleType)
(canContain CounterTopType KeyChainType)
(canContain CounterTopType KnifeType)
(canContain CounterTopType NewspaperType)
(canContain CounterTopType PotatoType)
(canContain CounterTopType RemoteControlType)
(canContain CounterTopType TomatoType)
(canContain DeskType BasketBallType)
(canContain DeskType KeyChainType)
(canContain DeskType NewspaperType)
(canContain DeskType RemoteControlType)
(canContain DiningTableType BaseballBatType)
(canContain DiningTableType BasketBallType)
(canContain DiningTableType ButterKnifeType)
(canContain DiningTableType KettleType)
(canContain DiningTableType KeyChainType)
(canContain DiningTableType KnifeType)
(canContain DiningTableType NewspaperType)
(canContain DiningTableType PotatoType)
(canContain DiningTableType RemoteControlType)
(canContain DiningTableType TomatoType)
(canContain DresserType BasketBallType)
(canContain DresserType KeyChainType)
(canContain DresserType NewspaperType)
(canContain DresserType RemoteControlType)
(canContain FridgeType PotatoType)
(canContain FridgeType TomatoType)
(canContain GarbageCanType NewspaperType)
(canContain GarbageCanType PotatoType)
(canContain GarbageCanType TomatoType)
(canContain MicrowaveType PotatoType)
(canContain MicrowaveType TomatoType)
(canContain SafeType KeyChainType)
(canContain SideTableType BaseballBatType)
(canContain SideTableType BasketBallType)
(canContain SideTableType ButterKnifeType)
(canContain SideTableType KettleType)
(canContain SideTableType KeyChainType)
(canContain SideTableType KnifeType)
(canContain SideTableType NewspaperType)
(canContain SideTableType PotatoType)
(canContain SideTableType RemoteControlType)
(canContain SideTableType TomatoType)
(canContain SinkBasinType ButterKnifeType)
(canContain SinkBasinType KettleType)
(canContain SinkBasinType KnifeType)
(canContain SinkBasinType PotatoType)
(canContain SinkBasinType TomatoType)
(canContain StoveBurnerType KettleType)
(canContain ToiletType NewspaperType)
(receptacleType Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletType)
(receptacleType ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 GarbageCanType)
(receptacleType DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTableType)
(receptacleType StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SafeType)
(receptacleType ToiletPaperHanger_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToasterType)
(receptacleType Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DresserType)
(receptacleType TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TVStandType)
(receptacleType HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(objectType Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TomatoType)
(objectType KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KeyChainType)
(objectType Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KettleType)
(objectType RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 RemoteControlType)
(objectType BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BasketBallType)
(objectType Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 NewspaperType)
(objectType ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ButterKnifeType)
(objectType TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TeddyBearType)
(objectType Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KnifeType)
(objectType Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PotatoType)
(objectType BaseballBat_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BaseballBatType)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_17_bar_0_bar_0_bar_30)
(cleanable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isClean Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable BaseballBat_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot BaseballBat_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle BaseballBat_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
(receptacleAtLocation Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(receptacleAtLocation Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_14_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_15_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_16_bar_2_bar_1_bar_45)
(objectAtLocation Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(objectAtLocation KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(objectAtLocation RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(objectAtLocation Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(objectAtLocation Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation BaseballBat_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 ButterKnifeType)
                                    (receptacleType ?r ToiletPaperHangerType)
                                    (inReceptacle ?o1 ?r)
                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 ButterKnifeType)
                                            (receptacleType ?r ToiletPaperHangerType)
                                            (inReceptacle ?o2 ?r)
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            