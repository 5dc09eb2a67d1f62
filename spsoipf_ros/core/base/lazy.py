"""``lazy``: a cached property for the objects built afresh every tick (core.method.costs)."""


class lazy:
    """Like ``functools.cached_property``, computed on first access and stored in the
    instance's ``__dict__`` (so later reads never call it), without the lock Python 3.11's
    takes on every first access (a microsecond each, a dozen times a tick); for objects
    used by one thread. Works on frozen dataclasses, whose ``__dict__`` it writes
    directly."""

    def __init__(self, function):
        self.function = function
        self.__doc__ = function.__doc__
        self.name = function.__name__

    def __set_name__(self, owner, name):
        self.name = name

    def __get__(self, instance, owner=None):
        if instance is None:
            return self
        value = instance.__dict__[self.name] = self.function(instance)
        return value
