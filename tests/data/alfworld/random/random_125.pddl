; task: find three newspaper and put them in cabinet
(define (problem plan_random_125)
(:domain alfred)
(:objects
agent1 - agent
Apple - object
Book - object
Boots - object
Bread - object
ButterKnife - object
Candle - object
Cup - object
DeskLamp - object
HandTowel - object
KeyChain - object
Newspaper - object
Pan - object
Pencil - object
TennisRacket - object
ToiletPaperRoll - object
Tomato - object
Vase - object
AppleType - otype
BookType - otype
BootsType - otype
BreadType - otype
ButterKnifeType - otype
CandleType - otype
CupType - otype
DeskLampType - otype
HandTowelType - otype
KeyChainType - otype
NewspaperType - otype
PanType - otype
PencilType - otype
TennisRacketType - otype
ToiletPaperRollType - otype
TomatoType - otype
VaseType - otype
CabinetType - rtype
CartType - rtype
CounterTopType - rtype
FridgeType - rtype
HandTowelHolderType - rtype
MicrowaveType - rtype
SinkType - rtype
SinkBasinType - rtype
Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
ToiletPaperRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_0_bar_0_bar_30 - location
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
(canContain CabinetType BookType)
(canContain CabinetType CandleType)
(canContain CabinetType CupType)
(canContain CabinetType HandTowelType)
(canContain CabinetType NewspaperType)
(canContain CabinetType PanType)
(canContain CabinetType ToiletPaperRollType)
(canContain CabinetType VaseType)
(canContain CartType CandleType)
(canContain CartType HandTowelType)
(canContain CartType ToiletPaperRollType)
(canContain CartType VaseType)
(canContain CounterTopType AppleType)
(canContain CounterTopType BookType)
(canContain CounterTopType BreadType)
(canContain CounterTopType ButterKnifeType)
(canContain CounterTopType CandleType)
(canContain CounterTopType CupType)
(canContain CounterTopType HandTowelType)
(canContain CounterTopType KeyChainType)
(canContain CounterTopType NewspaperType)
(canContain CounterTopType PanType)
(canContain CounterTopType PencilType)
(canContain CounterTopType TennisRacketType)
(canContain CounterTopType ToiletPaperRollType)
(canContain CounterTopType TomatoType)
(canContain CounterTopType VaseType)
(canContain FridgeType AppleType)
(canContain FridgeType BreadType)
(canContain FridgeType CupType)
(canContain FridgeType PanType)
(canContain FridgeType TomatoType)
(canContain HandTowelHolderType HandTowelType)
(canContain MicrowaveType AppleType)
(canContain MicrowaveType BreadType)
(canContain MicrowaveType CupType)
(canContain MicrowaveType TomatoType)
(canContain SinkBasinType AppleType)
(canContain SinkBasinType ButterKnifeType)
(canContain SinkBasinType CupType)
(canContain SinkBasinType HandTowelType)
(canContain SinkBasinType PanType)
(canContain SinkBasinType TomatoType)
(receptacleType HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SinkType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CartType)
(objectType Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BookType)
(objectType Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PencilType)
(objectType Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PanType)
(objectType KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KeyChainType)
(objectType ToiletPaperRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperRollType)
(objectType TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(objectType Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 NewspaperType)
(objectType Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TomatoType)
(objectType Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CupType)
(objectType DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskLampType)
(objectType Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BreadType)
(objectType Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BootsType)
(objectType Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 VaseType)
(objectType ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ButterKnifeType)
(objectType Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 AppleType)
(objectType Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CandleType)
(objectType HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelType)
(isReceptacleObject Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isReceptacleObject Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_10_bar_0_bar_0_bar_30)
(pickupable Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable ToiletPaperRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isCool DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isSliced Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isSliced Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle ToiletPaperRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(objectAtLocation Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(objectAtLocation KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation ToiletPaperRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Tomato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation Vase_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation ButterKnife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(objectAtLocation Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 NewspaperType)
                                    (receptacleType ?r CabinetType)
                                    (inReceptacle ?o1 ?r)

                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 NewspaperType)
                                            ;(receptacleType ?r CabinetType)
                                            (inReceptacle ?o2 ?r)
                                            (exists (?o3 - object)
                                                (and
                                                    (not (= ?o1 ?o3))
                                                    (not (= ?o2 ?o3))
                                                    (objectType ?o3 NewspaperType)
                                                    ;(receptacleType ?r CabinetType)
                                                    (inReceptacle ?o3 ?r)
                                                )
                                            )
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            