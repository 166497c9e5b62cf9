(define (problem plan_lamp_floorlamp)
(:domain alfred)
(:objects
agent1 - agent
CreditCard - object
DeskLamp - object
FloorLamp - object
KeyChain - object
Pillow - object
RemoteControl - object
CreditCardType - otype
DeskLampType - otype
FloorLampType - otype
KeyChainType - otype
PillowType - otype
RemoteControlType - otype
ArmChairType - rtype
CoffeeTableType - rtype
DrawerType - rtype
GarbageCanType - rtype
SideTableType - rtype
SofaType - rtype
FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain ArmChairType CreditCardType)
(canContain ArmChairType KeyChainType)
(canContain ArmChairType PillowType)
(canContain ArmChairType RemoteControlType)
(canContain CoffeeTableType CreditCardType)
(canContain CoffeeTableType KeyChainType)
(canContain CoffeeTableType RemoteControlType)
(canContain DrawerType CreditCardType)
(canContain DrawerType KeyChainType)
(canContain DrawerType RemoteControlType)
(canContain SideTableType CreditCardType)
(canContain SideTableType KeyChainType)
(canContain SideTableType RemoteControlType)
(canContain SofaType CreditCardType)
(canContain SofaType KeyChainType)
(canContain SofaType PillowType)
(canContain SofaType RemoteControlType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SofaType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChairType)
(receptacleType CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeTableType)
(receptacleType GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 GarbageCanType)
(objectType FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FloorLampType)
(objectType Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PillowType)
(objectType DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskLampType)
(objectType RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 RemoteControlType)
(objectType KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KeyChainType)
(objectType CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CreditCardType)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_6_bar_0_bar_0_bar_30)
(toggleable FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Sofa_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation RemoteControl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation KeyChain_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation CreditCard_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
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
                         (objectType ?o PillowType)
                         (holds ?a ?o)
                     )
                 )
             )
        )
    )
    