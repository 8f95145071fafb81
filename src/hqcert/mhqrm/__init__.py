"""MHQRM compliance (EASA MOC VTOL.2135): minimum ratings per cell and the cell verdicts.

Modules: :mod:`.matrix` (the matrix file, NOTE 2), :mod:`.ratings`, :mod:`.inputs`,
:mod:`.confidence` (the confidence rule), :mod:`.cell` (one cell's verdict), :mod:`.notes`
(NOTE 1 between cells), :mod:`.evaluate` (a phase, the matrix), :mod:`.results`.

The matrix (``requirements/mhqrm-vtol2135.yaml``) gives, per phase of flight, the minimum
acceptable rating of every cell *failure condition × atmospheric disturbance × flight
envelope*. Ratings are ordered ``SAT > ADQ > CON > unacceptable``; a Level maps to a rating
through :func:`hqcert.levels.level_to_rating` (1 → SAT, 2 → ADQ, 3 → CON, worse than
Level 3 → unacceptable).

Notes of the matrix are data (``notes.<id>.semantics``) and are applied here:

NOTE 1 (transient)
    The cell's minimum applies to a transient. The cells of the same failure condition and
    disturbance in every *more favourable* envelope must comply with their own minimum (a NOTE 1
    cell is compliant only when they are); "a better rating is expected when the disturbance
    level decreases" is checked and reported, not gated; "reached quickly and without
    exceptional piloting skill" is an open item that predicted-HQ criteria cannot show.
NOTE 2 (improbable combination)
    The cell has no rating of its own. When the combination is shown extremely improbable it is
    not considered (status ``not_considered``); otherwise the minimum is CON. Without such a
    showing the CON minimum applies.

Cell verdict
    The predicted rating is the worst over the applicable criteria of their nominal Levels.
    The probability of meeting the minimum, ``P(rating at least as good as required)``, comes
    from the Monte Carlo results of the criteria:

    * per-sample Level arrays (``sample_levels``, the same Monte Carlo samples for every
      criterion of the cell): the exact fraction of samples whose worst rating over the criteria
      meets the minimum;
    * Level probabilities only (``level_probabilities``): the per-criterion probabilities are
      combined by :attr:`ConfidenceRule.marginal_combination`, by default the Bonferroni
      (Fréchet) lower bound ``max(0, 1 − Σ (1 − p_i))``, valid whatever the dependence between
      criteria (the minimum over criteria is the *upper* Fréchet bound, not a conservative one),
      or the product under independence;
    * criteria without Monte Carlo results enter with their nominal Level (probability 0 or 1).

    A sample without a Level (undefined metric or worse than Level 3) does not meet any minimum.
    The cell is compliant when the decision value (the probability, or its Wilson score lower
    bound) is at least :attr:`ConfidenceRule.confidence`. Without any Monte Carlo result the
    verdict is the nominal predicted rating against the minimum (unless
    :attr:`ConfidenceRule.require_probability`).

Statuses: ``compliant``; ``rests_on_provisional`` (compliant, but the minimum or a criterion used
is provisional or illustrative; ``rests_on`` says which); ``not_compliant``; ``not_assessed``
(with the reason: no criterion results, an undefined criterion, n/a in the matrix, a NOTE 1
dependency not assessed); ``not_considered`` (NOTE 2, combination extremely improbable).
"""
