(define (problem plan_floor_quirk)
(:domain alfred)
(:objects
agent1 - agent
Apple - object
Bowl - object
Cup - object
Mug - object
Spoon - object
AppleType - otype
BowlType - otype
CupType - otype
MugType - otype
SpoonType - otype
CabinetType - rtype
CounterTopType - rtype
DiningTableType - rtype
FridgeType - rtype
SinkBasinType - rtype
Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain CabinetType BowlType)
(canContain CabinetType CupType)
(canContain CabinetType MugType)
(canContain CounterTopType AppleType)
(canContain CounterTopType BowlType)
(canContain CounterTopType CupType)
(canContain CounterTopType MugType)
(canContain CounterTopType SpoonType)
(canContain DiningTableType AppleType)
(canContain DiningTableType BowlType)
(canContain DiningTableType CupType)
(canContain DiningTableType MugType)
(canContain DiningTableType SpoonType)
(canContain FridgeType AppleType)
(canContain FridgeType BowlType)
(canContain FridgeType CupType)
(canContain FridgeType MugType)
(canContain SinkBasinType AppleType)
(canContain SinkBasinType BowlType)
(canContain SinkBasinType CupType)
(canContain SinkBasinType MugType)
(canContain SinkBasinType SpoonType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTableType)
(objectType Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MugType)
(objectType Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CupType)
(objectType Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 AppleType)
(objectType Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BowlType)
(objectType Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SpoonType)
(isReceptacleObject Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isReceptacleObject Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isReceptacleObject Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_4_bar_0_bar_0_bar_30)
(cleanable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Cup_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (cleanable ?o)
                            (objectType ?o MugType)
                            (receptacleType ?r DiningTableType)
                            (isClean ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    