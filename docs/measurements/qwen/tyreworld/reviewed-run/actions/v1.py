"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def put_wheel_on(wheel, hub):
    """Use put_wheel_on(wheel, hub) to mount the wheel w you have on the lifted, unfastened, free hub h. You need the wrench and the hub must be fastened. Afterwards you have the wheel and the hub is free.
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
    """put_in_boot(thing) is a learned action. It calls open, fetch, loosen, jack_up, undo, remove_wheel, put_away. (Written by learnact from the code: the learner gave no usable description.)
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
    """Use inflate_wheel(wheel) to inflate an intact, flat wheel. The wheel must be in the boot and you must have the pump. Afterwards you hold the inflated wheel.
    """
    if inflated(wheel):
        return
    if not have('pump'):
        if closed('boot'):
            open('boot')
        fetch('pump', 'boot')
    inflate(wheel)


def close_boot():
    """Function: close_boot Use close_boot to close the boot after all objects that are not nuts have been put in it. The boot must be open and you must have all objects except nuts. Afterwards you have the boot closed and the boot is empty.
    """
    # Everything held but nuts goes into the boot first, then the boot is closed.
    if closed('boot'):
        open('boot')
    for thing in objects('obj'):
        if have(thing) and thing not in objects('nut'):
            put_away(thing, 'boot')
    close('boot')
