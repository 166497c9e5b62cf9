; task: put all cds in toaster
(define (problem plan_random_133)
(:domain alfred)
(:objects
agent1 - agent
CD - object
CreditCard - object
FloorLamp - object
Pan - object
Potato - object
Statue - object
CDType - otype
CreditCardType - otype
FloorLampType - otype
PanType - otype
PotatoType - otype
StatueType - otype
BathtubBasinType - rtype
BedType - rtype
CartType - rtype
DiningTableType - rtype
DresserType - rtype
FridgeType - rtype
MicrowaveType - rtype
OttomanType - rtype
PaintingHangerType - rtype
ShelfType - rtype
SideTableType - rtype
SinkBasinType - rtype
ToasterType - rtype
ToiletType - rtype
Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin - receptacle
DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_2_bar_1_bar_45 - location
loc_bar_13_bar_2_bar_1_bar_45 - location
loc_bar_14_bar_0_bar_0_bar_30 - location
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
(canContain CartType StatueType)
(canContain DiningTableType CDType)
(canContain DiningTableType CreditCardType)
(canContain DiningTableType PanType)
(canContain DiningTableType PotatoType)
(canContain DiningTableType StatueType)
(canContain DresserType CDType)
(canContain DresserType CreditCardType)
(canContain DresserType StatueType)
(canContain FridgeType PanType)
(canContain FridgeType PotatoType)
(canContain MicrowaveType PotatoType)
(canContain OttomanType CreditCardType)
(canContain ShelfType CDType)
(canContain ShelfType CreditCardType)
(canContain ShelfType StatueType)
(canContain SideTableType CDType)
(canContain SideTableType CreditCardType)
(canContain SideTableType PanType)
(canContain SideTableType PotatoType)
(canContain SideTableType StatueType)
(canContain SinkBasinType PanType)
(canContain SinkBasinType PotatoType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletType)
(receptacleType Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToasterType)
(receptacleType PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PaintingHangerType)
(receptacleType Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ShelfType)
(receptacleType Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CartType)
(receptacleType Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DresserType)
(receptacleType Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 OttomanType)
(receptacleType Bed_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Microwave_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin BathtubBasinType)
(receptacleType DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTableType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(objectType Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PotatoType)
(objectType CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CDType)
(objectType Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PanType)
(objectType CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CreditCardType)
(objectType FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FloorLampType)
(objectType Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StatueType)
(isReceptacleObject Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_14_bar_0_bar_0_bar_30)
(cleanable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isClean CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isCool CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isToggled FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(holdsAny agent1)
(holds agent1 FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin)
(inReceptacle Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(receptacleAtLocation Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin loc_bar_13_bar_2_bar_1_bar_45)
(receptacleAtLocation DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(objectAtLocation CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(objectAtLocation Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (forall (?o - object)
                        (or
                            (and
                                (objectType ?o CDType)
                                (receptacleType ?r ToasterType)
                                (inReceptacle ?o ?r)
                            )
                            (or
                                (not (objectType ?o CDType))
                            )
                        )
                    )
                )
            )
        )
    )
    