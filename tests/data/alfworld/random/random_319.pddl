; task: cool some mug and put it in sidetable
(define (problem plan_random_319)
(:domain alfred)
(:objects
agent1 - agent
Egg - object
Mug - object
SoapBottle - object
EggType - otype
MugType - otype
SoapBottleType - otype
BedType - rtype
CabinetType - rtype
CounterTopType - rtype
DresserType - rtype
FridgeType - rtype
PaintingHangerType - rtype
SideTableType - rtype
Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_2_bar_1_bar_45 - location
loc_bar_8_bar_2_bar_1_bar_45 - location
loc_bar_9_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain CabinetType MugType)
(canContain CabinetType SoapBottleType)
(canContain CounterTopType EggType)
(canContain CounterTopType MugType)
(canContain CounterTopType SoapBottleType)
(canContain DresserType MugType)
(canContain FridgeType EggType)
(canContain FridgeType MugType)
(canContain SideTableType EggType)
(canContain SideTableType MugType)
(canContain SideTableType SoapBottleType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PaintingHangerType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DresserType)
(receptacleType Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(objectType Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 EggType)
(objectType SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SoapBottleType)
(objectType Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MugType)
(isReceptacleObject Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_9_bar_0_bar_0_bar_30)
(cleanable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isCool SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isToggled SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (coolable ?o)
                            (objectType ?o MugType)
                            (receptacleType ?r SideTableType)
                            (isCool ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    