"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def clear_block(block):
    """Use clear_block(block) to recursively check all the blocks on top of the target block until it finds a clear one or reaches the base of the tower.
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
    """Function put_on(block, target): Use put_on(block, target) to pick up a block and place it on another block. The block must be clear and the target block must not be on top of the block you are moving. Afterwards the block is placed on the target block and both blocks are clear.
    """
    if on(block, target):
        return
    for other in objects():
        if holding(other):
            Putdown(other)
    above = []
    top = block
    while not clear(top):
        for other in objects():
            if on(other, top):
                top = other
                above.append(other)
                break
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
    # Put back what stood on block, so that a goal reached before stays reached.
    under = block
    for other in above:
        if other == target or not on_table(other) or not clear(other):
            break
        Pickup(other)
        Stack(other, under)
        under = other
