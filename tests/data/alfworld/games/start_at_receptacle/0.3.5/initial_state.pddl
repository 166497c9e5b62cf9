(define (problem plan_start_at_receptacle)
(:domain alfred)
(:objects
agent1 - agent
Apple - object
Bread - object
Egg - object
Pan - object
Plate - object
Potato - object
AppleType - otype
BreadType - otype
EggType - otype
PanType - otype
PlateType - otype
PotatoType - otype
CabinetType - rtype
CounterTopType - rtype
FridgeType - rtype
MicrowaveType - rtype
StoveBurnerType - rtype
ToasterType - rtype
Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
)
(:init
(= (total-cost) 0)
(canContain CabinetType PanType)
(canContain CabinetType PlateType)
(canContain CounterTopType AppleType)
(canContain CounterTopType BreadType)
(canContain CounterTopType EggType)
(canContain CounterTopType PanType)
(canContain CounterTopType PlateType)
(canContain CounterTopType PotatoType)
(canContain FridgeType AppleType)
(canContain FridgeType BreadType)
(canContain FridgeType EggType)
(canContain FridgeType PanType)
(canContain FridgeType PlateType)
(canContain FridgeType PotatoType)
(canContain MicrowaveType AppleType)
(canContain MicrowaveType BreadType)
(canContain MicrowaveType EggType)
(canContain MicrowaveType PlateType)
(canContain MicrowaveType PotatoType)
(canContain StoveBurnerType PanType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToasterType)
(objectType Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PanType)
(objectType Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 AppleType)
(objectType Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PotatoType)
(objectType Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PlateType)
(objectType Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 EggType)
(objectType Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BreadType)
(isReceptacleObject Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isReceptacleObject Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(opened Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_1_bar_2_bar_1_bar_45)
(cleanable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isCool Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isClean Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(holdsAny agent1)
(holds agent1 Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Plate_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (coolable ?o)
                            (objectType ?o AppleType)
                            (receptacleType ?r CounterTopType)
                            (isCool ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    