"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def carry_ball(ball, room):
    """Bring one ball into a room from any state: the robot goes to the ball, picks it up with a free gripper, goes to the room and drops it there.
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


def carry_balls(*pairs):
    """Reach a whole goal of the form 'ball1 is in roomb, ball2 is in rooma' in one call. Write the goal's balls in the goal's own order, each ball followed by its room: for the goal 'ball2 is in rooma and ball1 is in roomb' call carry_balls('ball2', 'rooma', 'ball1', 'roomb').
    """
    # Pairs as the goal names them: ball, room, ball, room, ...
    for i in range(0, len(pairs) - 1, 2):
        carry_ball(pairs[i], pairs[i + 1])
