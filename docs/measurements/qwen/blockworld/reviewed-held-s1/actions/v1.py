"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def clear_block(block):
    """Take every block off the given block, however high the tower above it, putting them on the table, so that the block is clear.
    """
    if clear(block):
        return
    for other in objects():
        if on(other, block):
            clear_block(other)
            Unstack(other, block)
            Putdown(other)
            return


def put_on(block, target):
    """Put block on target from any state: it first puts down what the arm holds and clears both blocks, then moves block onto target.
    """
    if on(block, target):
        return
    for other in objects():
        if holding(other):
            Putdown(other)
    clear_block(block)
    clear_block(target)
    if on_table(block):
        Pickup(block)
    else:
        for below in objects():
            if on(block, below):
                Unstack(block, below)
                break
    Stack(block, target)


def put_all_on(*pairs):
    """Reach a whole goal of the form 'x is on y, z is on w' in one call. Write the goal's blocks in the goal's own order, each block followed by what it must be on: for the goal 'b3 is on b1 and b2 is on b3' call put_all_on('b3', 'b1', 'b2', 'b3'). It moves the blocks in an order that works, from any state.
    """
    # Pairs as the goal names them: block, target, block, target, ...
    wanted = [(pairs[i], pairs[i + 1]) for i in range(0, len(pairs) - 1, 2)]
    placed = [block for block, _ in wanted]
    for _ in range(len(wanted) + 1):
        todo = [(b, t) for b, t in wanted if not on(b, t)]
        if not todo:
            return
        for block, target in todo:
            # Build from the bottom up: a target that must itself move waits.
            if target in [b for b, _ in todo]:
                continue
            put_on(block, target)
            break
