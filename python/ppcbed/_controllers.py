"""Controllers written in Python: the contract (see ControllerBase) and the registry that lets
scenarios, sweeps and leagues name them like the built-in ones."""
import atexit
import inspect

from . import _ppcbed

_registered = set()


class ControllerBase:
    """Optional base of a Python controller; the contract is what the C++ loop calls
    (src/loop/controller.h), and any object with these members works:

        name = "mypd"                                 label of its runs (default: class name)
        states = [("integral", "m*s")]                internal state: (name, unit)
        signals = [("s", "-"), ("P", "[x1]", "funnel")]  trace signals; role: plain | funnel |
                                                      funnel_index | decay_rate
        def initial_state(self, ctx): return [0.0]    internal state at t = 0
        def evaluate(self, ctx, state): return v, state_dot, signals

    ctx has t [s], x (the measured plant state), reference (y_d and its derivatives), y_d,
    e = x1 − y_d and input_limit (ū). The loop integrates state_dot over the control period and
    saturates v at the actuator. evaluate must not change self: the state is the caller's, and
    one object serves every run of a threaded sweep (each call holds the GIL)."""

    states = ()
    signals = ()

    def initial_state(self, ctx):
        return []


def _parameters(factory):
    """The keyword parameters a controller class or function takes (its scenario keys)."""
    target = factory.__init__ if inspect.isclass(factory) else factory
    keys = []
    for p in inspect.signature(target).parameters.values():
        if p.name == "self":
            continue
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            raise ValueError("register_controller: %s takes *args/**kwargs; name its parameters (they are the "
                             "scenario's controller keys)" % getattr(factory, "__name__", factory))
        keys.append(p.name)
    return keys


def register_controller(factory, name=None, summary=None):
    """Makes `factory` (a controller class, or a function returning a controller) available by
    name: `controller: {name: NAME, kp: 3}` in a scenario builds factory(kp=3), and sweeps and
    leagues take NAME in their controller lists. Returns the name."""
    name = name or getattr(factory, "name", None) or factory.__name__
    summary = summary or ("Python controller %s.%s" % (factory.__module__, factory.__qualname__))
    _ppcbed.register_controller(name, factory, ["name"] + _parameters(factory), summary)
    _registered.add(name)
    return name


def unregister_controller(name):
    _registered.discard(name)
    return _ppcbed.unregister_controller(name)


def controllers():
    """Every controller name a scenario may use: the built-in ones, then those registered."""
    return list(_ppcbed.controller_names())


@atexit.register
def _unregister_all():
    for name in list(_registered):
        _ppcbed.unregister_controller(name)
    _registered.clear()


class TemporaryRegistrations:
    """Controller objects in a sweep's controller list, registered under their names for the
    sweep (the object itself, shared by its runs)."""

    def __init__(self, controllers):
        self.names = []
        self._added = []
        for c in controllers:
            if isinstance(c, str):
                self.names.append(c)
                continue
            name = _ppcbed.check_controller(c)
            if name in _ppcbed.controller_names() and name not in _registered:
                raise ValueError("controller name %r is taken; give the object another `name`" % name)
            if name in _registered:
                raise ValueError("controller name %r is registered already; give the object another `name`" % name)
            _ppcbed.register_controller(name, (lambda obj: (lambda: obj))(c), ["name"],
                                        "Python controller object %r" % (c,))
            self._added.append(name)
            self.names.append(name)

    def __enter__(self):
        return self.names

    def __exit__(self, *exc):
        for name in self._added:
            _ppcbed.unregister_controller(name)
