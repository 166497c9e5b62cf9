; task: examine the winebottle with the floorlamp
(define (problem plan_random_322)
(:domain alfred)
(:objects
agent1 - agent
BasketBall - object
CreditCard - object
DeskLamp - object
FloorLamp - object
Kettle - object
SoapBottle - object
ToiletPaper - object
WineBottle - object
BasketBallType - otype
CreditCardType - otype
DeskLampType - otype
FloorLampType - otype
KettleType - otype
SoapBottleType - otype
ToiletPaperType - otype
WineBottleType - otype
BathtubBasinType - rtype
CounterTopType - rtype
DeskType - rtype
DiningTableType - rtype
DrawerType - rtype
FridgeType - rtype
MicrowaveType - rtype
SideTableType - rtype
SinkBasinType - rtype
SofaType - rtype
StoveBurnerType - rtype
ToiletType - rtype
WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
ToiletPaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_2_bar_1_bar_45 - location
loc_bar_13_bar_2_bar_1_bar_45 - location
loc_bar_14_bar_2_bar_1_bar_45 - location
loc_bar_15_bar_0_bar_0_bar_30 - location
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
(canContain CounterTopType BasketBallType)
(canContain CounterTopType CreditCardType)
(canContain CounterTopType KettleType)
(canContain CounterTopType SoapBottleType)
(canContain CounterTopType ToiletPaperType)
(canContain CounterTopType WineBottleType)
(canContain DeskType BasketBallType)
(canContain DeskType CreditCardType)
(canContain DeskType SoapBottleType)
(canContain DeskType ToiletPaperType)
(canContain DeskType WineBottleType)
(canContain DiningTableType BasketBallType)
(canContain DiningTableType CreditCardType)
(canContain DiningTableType KettleType)
(canContain DiningTableType SoapBottleType)
(canContain DiningTableType ToiletPaperType)
(canContain DiningTableType WineBottleType)
(canContain DrawerType CreditCardType)
(canContain DrawerType SoapBottleType)
(canContain DrawerType ToiletPaperType)
(canContain FridgeType WineBottleType)
(canContain SideTableType BasketBallType)
(canContain SideTableType CreditCardType)
(canContain SideTableType KettleType)
(canContain SideTableType SoapBottleType)
(canContain SideTableType ToiletPaperType)
(canContain SideTableType WineBottleType)
(canContain SinkBasinType KettleType)
(canContain SofaType BasketBallType)
(canContain SofaType CreditCardType)
(canContain StoveBurnerType KettleType)
(canContain ToiletType SoapBottleType)
(canContain ToiletType ToiletPaperType)
(receptacleType DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTableType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin BathtubBasinType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType Desk_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SofaType)
(receptacleType Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(objectType WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 WineBottleType)
(objectType BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BasketBallType)
(objectType SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SoapBottleType)
(objectType DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskLampType)
(objectType ToiletPaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperType)
(objectType Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KettleType)
(objectType CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CreditCardType)
(objectType FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FloorLampType)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_15_bar_0_bar_0_bar_30)
(coolable WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable ToiletPaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle ToiletPaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin)
(inReceptacle Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
(receptacleAtLocation Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(receptacleAtLocation Toilet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_14_bar_2_bar_1_bar_45)
(objectAtLocation WineBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_14_bar_2_bar_1_bar_45)
(objectAtLocation BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_14_bar_2_bar_1_bar_45)
(objectAtLocation SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(objectAtLocation DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_14_bar_2_bar_1_bar_45)
(objectAtLocation ToiletPaper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(objectAtLocation Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
)

        (:goal
             (and
                 (exists (?ot - object
                          ?r - receptacle
                          ?a - agent
                          ?l - location)
                     (and
                         (objectType ?ot FloorLampType)
                         (toggleable ?ot)
                         (isToggled ?ot)
                         (receptacleAtLocation ?r ?l)
                         (atLocation ?a ?l)
                         (inReceptacle ?ot ?r)
                     )
                 )
                 (exists (?o - object
                          ?a - agent)
                     (and
                         (objectType ?o WineBottleType)
                         (holds ?a ?o)
                     )
                 )
             )
        )
    )
    