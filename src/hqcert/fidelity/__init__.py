"""CS-FSTD(H) model fidelity: how close the model is to the aircraft.

Modules: :mod:`.tolerances` (the requirement file and its schema), :mod:`.bands`,
:mod:`.evaluation`, :mod:`.stability`, :mod:`.free_response` (the tolerance engine),
:mod:`.results`, :mod:`.reference_data` (reference data and its import), :mod:`.alignment`
(reference and model on one grid),
:mod:`.frequency` (frequency-domain fidelity), :mod:`.cards` (the test cards of a plan).

``requirements/cs-fstd-h.yaml`` lists the helicopter FSTD validation tests (FAA 14 CFR Part 60
App. C Table C2A, the lineage of EASA CS-FSTD(H)), each with checks: one tolerance on one
quantity. :func:`load_tolerances` reads it. The engine applies
these rules:

* Band of a check (:func:`band`): ``abs`` alone; ``rel · |basis|`` alone; both under the
  greater-of rule ("X % or Y units", the less restrictive may be used),
  ``max(abs, rel · |basis|)``. The basis is the check's ``rel_basis``: ``full_scale`` (the
  parameter's full normal operating range from neutral, e.g. 100 % travel: control position ±5 %
  is 5 % of travel, not of the local value), ``reference_value`` (the reference value, per sample
  on a time history), ``change_from_trim`` (the reference change from the trim value) or
  ``reference_change`` (the total change in the reference test). Engineering-simulator reference
  data instead of flight test: the band is :data:`ENGINEERING_REFERENCE_FRACTION` (20 %) of the
  flight-test band.
* Time histories (:func:`compare_time_history`) fail when ``|model − reference|`` exceeds the band
  at any sample of the compared window; snapshots (:func:`compare_snapshot`) point by point.
* Alternative groups: a group passes when any member passes.
* Control dynamics (:func:`free_response`): steady states aligned; the time to the first zero
  crossing ``P0`` within ±10 %, the full-cycle periods ``Pn`` within ±10 (n + 1) %; the first
  overshoot within ±10 % of ``A1`` and later ones within ±20 % of ``A1``; only overshoots above
  5 % of the initial displacement count and their number must match within ±1; an overdamped
  reference: the time to 90 % of the change within ±10 %, and no significant model overshoot.
* Dynamic stability (:func:`dynamic_stability`): period ±10 %, and time to half/double ±10 % or
  damping ratio ±0.02; non-oscillatory: ±3° pitch and ±5 kt over 20 s.
* Transport delay (:func:`transport_delay`): at most 150 ms (Level B), 100 ms (Levels C, D).

:func:`evaluate_test` applies every check of a test to model and reference data and gives the
test verdict; a check without data is "not assessed", never a pass. Every result is a frozen
dataclass with ``to_dict()``.
"""
