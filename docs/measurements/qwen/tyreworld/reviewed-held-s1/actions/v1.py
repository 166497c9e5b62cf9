"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def put_wheel_on(wheel, hub):
    """For a goal sentence 'wheel r1 is on hub the-hub1' write put_wheel_on('r1', 'the-hub1'). From any state it opens the boot, takes the wrench, the jack and the wheel, takes off the wheel that is on the hub (you hold it afterwards) and leaves the hub on the ground with its nut tight.
    """
    # From any state: whatever is on the hub comes off and stays held, the nut ends tight.
    def nut_of(hub):
        for nut in objects('nut'):
            if tight(nut, hub) or loose(nut, hub):
                return nut
        for nut in objects('nut'):
            if have(nut) and nut[-1] == hub[-1]:
                return nut
        for nut in objects('nut'):
            if have(nut):
                return nut
    if on(wheel, hub):
        return
    if closed('boot'):
        open('boot')
    if not have('wrench'):
        fetch('wrench', 'boot')
    nut = nut_of(hub)
    if on_ground(hub):
        if tight(nut, hub):
            loosen(nut, hub)
        if not have('jack'):
            fetch('jack', 'boot')
        jack_up(hub)
    if fastened(hub):
        undo(nut, hub)
    for other in objects('wheel'):
        if on(other, hub):
            remove_wheel(other, hub)
    if not have(wheel):
        fetch(wheel, 'boot')
    put_on_wheel(wheel, hub)
    do_up(nut, hub)
    jack_down(hub)
    tighten(nut, hub)


def put_in_boot(thing):
    """For a goal sentence 'w1 is in the boot' write put_in_boot('w1'). A wheel that is on a hub is taken off first. Call close_boot() after it when the goal also says the boot is closed.
    """
    # From any state: a wheel on a hub is taken off first (the hub is left raised and empty).
    if in_(thing, 'boot'):
        return
    if closed('boot'):
        open('boot')
    for hub in objects('hub'):
        if thing in objects('wheel') and on(thing, hub):
            if not have('wrench'):
                fetch('wrench', 'boot')
            nut = None
            for n in objects('nut'):
                if tight(n, hub) or loose(n, hub):
                    nut = n
            if on_ground(hub):
                if tight(nut, hub):
                    loosen(nut, hub)
                if not have('jack'):
                    fetch('jack', 'boot')
                jack_up(hub)
            if fastened(hub):
                undo(nut, hub)
            remove_wheel(thing, hub)
    put_away(thing, 'boot')


def inflate_wheel(wheel):
    """For a goal sentence 'wheel r1 is inflated' write inflate_wheel('r1'). It takes the pump from the boot when you do not hold it.
    """
    if inflated(wheel):
        return
    if not have('pump'):
        if closed('boot'):
            open('boot')
        fetch('pump', 'boot')
    inflate(wheel)


def close_boot():
    """For goal sentences 'the boot is closed', 'jack is in the boot', 'wrench is in the boot' or 'pump is in the boot' write close_boot(): everything you hold except nuts goes into the boot, then the boot is closed. Call it last.
    """
    # Everything held but nuts goes into the boot first, then the boot is closed.
    if closed('boot'):
        open('boot')
    for thing in objects('obj'):
        if have(thing) and thing not in objects('nut'):
            put_away(thing, 'boot')
    close('boot')
