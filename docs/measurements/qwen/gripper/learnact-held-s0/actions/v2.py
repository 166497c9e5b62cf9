"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def pickup_from_room(ball_name, room_name):
    """pickup_from_room(ball_name, room_name) is a learned action. It calls pick. (Written by learnact from the code: the learner gave no usable description.)
    """
    if at(ball_name, room_name) and free('left'):
        pick(ball_name, room_name, 'left')
        return True
    elif at(ball_name, room_name) and free('right'):
        pick(ball_name, room_name, 'right')
        return True
    else:
        return False
