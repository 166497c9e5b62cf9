; task: put a hot egg in garbagecan
(define (problem plan_random_304)
(:domain alfred)
(:objects
agent1 - agent
Boots - object
Cloth - object
Egg - object
PaperTowel - object
Pillow - object
Plunger - object
TennisRacket - object
BootsType - otype
ClothType - otype
EggType - otype
PaperTowelType - otype
PillowType - otype
PlungerType - otype
TennisRacketType - otype
CoffeeMachineType - rtype
GarbageCanType - rtype
HandTowelHolderType - rtype
MicrowaveType - rtype
SafeType - rtype
ToiletPaperHangerType - rtype
TowelHolderType - rtype
Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
PaperTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_2_bar_1_bar_45 - location
)
(:init
(= (total-cost) 0)
(canContain GarbageCanType ClothType)
(canContain GarbageCanType EggType)
(canContain GarbageCanType PaperTowelType)
(canContain MicrowaveType EggType)
(receptacleType GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 GarbageCanType)
(receptacleType ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeMachineType)
(receptacleType TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolderType)
(receptacleType Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SafeType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(objectType Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PlungerType)
(objectType Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PillowType)
(objectType TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(objectType PaperTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PaperTowelType)
(objectType Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BootsType)
(objectType Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ClothType)
(objectType Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 EggType)
(openable HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_1_bar_2_bar_1_bar_45)
(pickupable Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isSliced Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable PaperTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn PaperTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isToggled Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle PaperTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Safe_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation PaperTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (heatable ?o)
                            (objectType ?o EggType)
                            (receptacleType ?r GarbageCanType)
                            (isHot ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    