"""The article's own studies: its tables, its printed equations, and what we did with them.

Everything in this subpackage is about *the article* (Elhami et al., "Analysis of Off-road
Performance for a Tracked Vehicle"): what it printed, and the studies that put it beside the
consistent model.  The general library (the model, inputs, solver, metrics and the modules that
go beyond the article) is outside it and never imports it.

- :mod:`trackmodel.article.tables`   - Tables 1-3, the hill text, limits and claims, as printed;
  what the tables themselves imply
- :mod:`trackmodel.article.printed`  - the printed equations (6)-(14) and (1)-(3) built literally,
  run on the library's solver, and the effect of each printed difference
- :mod:`trackmodel.article.errata`   - the errata page's sections: each one's table and summary
  rows, and the wording of an effect
- :mod:`trackmodel.article.amcp`     - an independent AMCP-706-356-style reference model (Table 3)
- :mod:`trackmodel.article.identify` - the unpublished parameters fitted to Table 1 (the
  ``identified`` set, and the hill geometry it was fitted on: :func:`identified_hill`)
- :mod:`trackmodel.article.identify_checks` - elasticities and physical plausibility of a fitted set
- :mod:`trackmodel.article.identify_intervals` - the Table 1 fit as maximum likelihood
- :mod:`trackmodel.article.identify_report` - the identification page's sentences and tables
- :mod:`trackmodel.article.settling_study` - settling-time definitions against Table 1
- :mod:`trackmodel.article.numerics` - Tables 1 and 3 rerun with the article's probable numerics

The names of :mod:`~trackmodel.article.tables` and :mod:`~trackmodel.article.printed` are
re-exported here, so ``from trackmodel.article import TABLE1, printed_state_space`` and
``from trackmodel import article; article.literal_effect(...)`` work as they did when this was
one module.  The other studies are imported by their path (``from trackmodel.article import
amcp``).
"""
from .printed import *  # noqa: F401,F403
from .printed import __all__ as _printed_all
from .tables import *  # noqa: F401,F403
from .tables import __all__ as _tables_all

__all__ = list(_tables_all) + list(_printed_all)
