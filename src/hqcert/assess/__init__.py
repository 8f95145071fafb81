"""The assessment pipeline: the plan schema, the run, the results model.

The package is also the public verb: ``hqcert.assess(plan, aircraft=None, criteria=None, ...)``
runs a plan (:func:`hqcert.assess.public.assess`, also ``hqcert.api.assess``), while
``hqcert.assess.plan``, ``.run``, ``.results``… stay importable as modules.
"""

import sys
import types


class _CallablePackage(types.ModuleType):
    def __call__(self, *args, **kwargs):
        """Run an assessment plan: :func:`hqcert.assess.public.assess`."""
        from hqcert.assess.public import assess

        return assess(*args, **kwargs)


sys.modules[__name__].__class__ = _CallablePackage
