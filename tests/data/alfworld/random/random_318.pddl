; task: put two tennisracket in countertop
(define (problem plan_random_318)
(:domain alfred)
(:objects
agent1 - agent
Book - object
Boots - object
CreditCard - object
Kettle - object
Laptop - object
Lettuce - object
Newspaper - object
Potato - object
Spatula - object
SprayBottle - object
TennisRacket - object
TissueBox - object
WineBottle - object
BookType - otype
BootsType - otype
CreditCardType - otype
KettleType - otype
LaptopType - otype
LettuceType - otype
NewspaperType - otype
PotatoType - otype
SpatulaType - otype
SprayBottleType - otype
TennisRacketType - otype
TissueBoxType - otype
WineBottleType - otype
CounterTopType - rtype
FridgeType - rtype
TowelHolderType - rtype
Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
SprayBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Spatula_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TennisRacket_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain CounterTopType BookType)
(canContain CounterTopType CreditCardType)
(canContain CounterTopType KettleType)
(canContain CounterTopType LaptopType)
(canContain CounterTopType LettuceType)
(canContain CounterTopType NewspaperType)
(canContain CounterTopType PotatoType)
(canContain CounterTopType SpatulaType)
(canContain CounterTopType SprayBottleType)
(canContain CounterTopType TennisRacketType)
(canContain CounterTopType TissueBoxType)
(canContain CounterTopType WineBottleType)
(canContain FridgeType LettuceType)
(canContain FridgeType PotatoType)
(canContain FridgeType WineBottleType)
(receptacleType TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolderType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(objectType Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KettleType)
(objectType WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 WineBottleType)
(objectType Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BookType)
(objectType SprayBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SprayBottleType)
(objectType TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TissueBoxType)
(objectType CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CreditCardType)
(objectType Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PotatoType)
(objectType TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(objectType Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BootsType)
(objectType Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaptopType)
(objectType TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(objectType Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LettuceType)
(objectType Spatula_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SpatulaType)
(objectType Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 NewspaperType)
(objectType TennisRacket_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_4_bar_0_bar_0_bar_30)
(cleanable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable SprayBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isToggled TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isToggled Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Spatula_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Spatula_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TennisRacket_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle SprayBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Spatula_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation TowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation SprayBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Lettuce_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Spatula_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Newspaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 TennisRacketType)
                                    (receptacleType ?r CounterTopType)
                                    (inReceptacle ?o1 ?r)
                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 TennisRacketType)
                                            (receptacleType ?r CounterTopType)
                                            (inReceptacle ?o2 ?r)
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            