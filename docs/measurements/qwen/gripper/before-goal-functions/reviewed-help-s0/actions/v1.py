"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def carry_ball(ball, room):
    """Use carry_ball(ball, room) to bring a ball to a room from wherever it is: Robby walks to the ball, picks it up with a free gripper (dropping another ball if both are full), walks to the room and drops the ball there. It does nothing if the ball is already in that room.
    """
    def robot_room():
        for room in objects('room'):
            if at_robby(room):
                return room
    if at(ball, room):
        return
    hand = None
    for gripper in objects('gripper'):
        if carry(ball, gripper):
            hand = gripper
    if hand is None:
        there = None
        for other in objects('room'):
            if at(ball, other):
                there = other
        if robot_room() != there:
            move(robot_room(), there)
        for gripper in objects('gripper'):
            if hand is None and free(gripper):
                hand = gripper
        if hand is None:
            hand = objects('gripper')[0]
            for other in objects('ball'):
                if carry(other, hand):
                    drop(other, there, hand)
        pick(ball, there, hand)
    if robot_room() != room:
        move(robot_room(), room)
    drop(ball, room, hand)
