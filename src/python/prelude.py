# Runs once when a learnact sandbox interpreter starts, in a namespace that learned code never
# sees. It captures print() output and defines the guarded attribute helpers.


class _LearnactStdout:
    def write(self, text):
        return _learnact_write(str(text))

    def flush(self):
        pass


_learnact_stdout = _LearnactStdout()


class ActionFailed(Exception):
    """Raised by a basic action in strict mode when the environment rejects it."""


class SandboxStop(BaseException):
    """Stops a learned action that has spent its budget."""


def _learnact_dunder(name):
    # Only an exact str is accepted: a subclass could lie about its own contents.
    if type(name) is not str:
        raise TypeError("attribute names must be plain strings in learned actions")
    return not _learnact_attr_ok(name)


_real_getattr = getattr
_real_setattr = setattr
_real_delattr = delattr
_real_hasattr = hasattr


def _safe_getattr(obj, name, *default):
    if _learnact_dunder(name):
        raise AttributeError("attribute %r is not available in learned actions" % (name,))
    return _real_getattr(obj, name, *default)


def _safe_setattr(obj, name, value):
    if _learnact_dunder(name):
        raise AttributeError("attribute %r is not available in learned actions" % (name,))
    return _real_setattr(obj, name, value)


def _safe_delattr(obj, name):
    if _learnact_dunder(name):
        raise AttributeError("attribute %r is not available in learned actions" % (name,))
    return _real_delattr(obj, name)


def _safe_hasattr(obj, name):
    if _learnact_dunder(name):
        return False
    return _real_hasattr(obj, name)
