# EASA MOC VTOL.2135, Modified Handling Qualities Rating Method (MHQRM): minimum acceptable
# handling-qualities ratings per phase of flight. Read by hqcert.mhqrm.matrix.load_mhqrm().
#
# Every value below comes from public secondary sources quoting MOC VTOL.2135
# (MOC-VTOL.2135-secondary); nothing is added. Status words, as in HQ-secondary:
#   sourced      read in a public document or in two independent secondary sources;
#   provisional  a single secondary source or a reproduction not checked against the document
#                itself: results that use it are marked;
#   illustrative no public number: a placeholder or an applicant assumption.
#
# The cruise table, as printed in the reference (rows failure condition, columns atmospheric
# disturbance, each split into flight envelope NFE / OFE / LFE):
#
#                      light           moderate              severe
#                      NFE OFE LFE     NFE OFE       LFE      NFE OFE       LFE
#   nominal            SAT SAT SAT     SAT SAT       ADQ+N1   SAT ADQ+N1    CON+N1
#   probable/remote    SAT SAT SAT     SAT ADQ+N1    CON+N1   ADQ CON+N1    CON+N1
#   extremely remote   SAT ADQ CON     ADQ CON+N1    N2       CON N2        N2
#
# N1 = NOTE 1, N2 = NOTE 2 (see `notes`). The cells below encode it as `rating` (the minimum
# acceptable rating; none for a NOTE 2 cell, whose rating comes from the note) and `notes`; the
# semantics of each note are data in `notes.<id>.semantics` (hqcert.mhqrm applies them).
#
# A cell is met when the rating is at least as good as `rating` (SAT > ADQ > CON > unacceptable).
# `rating: n/a` (not used by the cruise table) marks a combination the matrix does not assess.

schema_version: 1
title: >-
  EASA MOC VTOL.2135 - Modified Handling Qualities Rating Method (MHQRM): minimum acceptable HQ
  levels
document: MOC VTOL.2135
documents:
  MOC VTOL.2135: >-
    EASA Means of Compliance with the Special Condition for VTOL aircraft (MOC SC-VTOL),
    MOC VTOL.2135 "Minimum Acceptable Handling Qualities Rating", with the example table
    "Phase of flight: CRUISE (Example)".
  EAR_TOC: >-
    EASA Easy Access Rules for small-category VCA, table of contents (section titles 'MOC
    VTOL.2135 Minimum Acceptable Handling Qualities Rating' and 'Phase of flight: CRUISE
    (Example)'):
    https://www.easa.europa.eu/en/document-library/easy-access-rules/online-publications/easy-access-rules-small-category-vca?page=3
  EAR_SC_definitions: >-
    EASA Easy Access Rules for small-category VCA, SC-VTOL definitions (VTOL.2000):
    https://www.easa.europa.eu/en/document-library/easy-access-rules/online-publications/easy-access-rules-small-category-vca?page=7
  MOC_quotes_secondary: public eVTOL sizing-tool files quoting MOC SC-VTOL Issue 2
  ED295: >-
    EUROCAE VTOL working group (ED-295):
    https://www.unmannedairspace.info/emerging-regulations/eurocae-call-for-document-project-editors-for-vertical-take-off-and-landing-working-group/
  PoliMi-eVTOL: >-
    Aerodynamic Model Development and Fidelity Assessment for eVTOL Predicted Handling Qualities,
    Politecnico di Milano (the reference small lift+cruise eVTOL). Its Figure 1 reproduces the
    MOC VTOL.2135 cruise example.
  MOC-VTOL.2135-secondary: >-
    Public secondary sources quoting EASA MOC VTOL.2135 (MHQRM matrices, dimensions and their
    definitions).
source: >-
  Public secondary sources quoting MOC VTOL.2135; section titles confirmed in the EASA Easy Access
  Rules for small-category VCA; cell values are the cruise example as printed in Figure 1 of
  "Aerodynamic Model Development and Fidelity Assessment for eVTOL Predicted Handling Qualities"
  (Politecnico di Milano)
compliance_rule: >-
  A cell is met when the (worst / agreed-statistic) assigned HQR <= hqr_max of the required level.
  n/a = combination not assessed.

ratings:
  SAT:
    name: Satisfactory
    hqr_min: 1
    hqr_max: 3
    cooper_harper_level: 1
    meaning: desired performance with routine pilot effort/attention (HQRM heritage)
    status: sourced
    status_note: HQ-secondary (sourced); MOC-VTOL.2135-secondary gives confidence medium
  ADQ:
    name: Adequate
    hqr_min: 4
    hqr_max: 6
    cooper_harper_level: 2
    meaning: adequate for continued safe flight and landing; increased workload/compensation
    status: sourced
    status_note: HQ-secondary (sourced); MOC-VTOL.2135-secondary gives confidence medium
  CON:
    name: Controllable
    hqr_min: 7
    hqr_max: 8
    cooper_harper_level: 3
    meaning: >-
      not adequate for continued safe flight and landing, but controllable to return to a safe
      condition/envelope or reconfigure
    status: sourced
    status_note: HQ-secondary (sourced); MOC-VTOL.2135-secondary gives confidence medium
  unacceptable:
    name: Unacceptable
    hqr_min: 9
    hqr_max: 10
    meaning: never meets a requirement
    status: sourced
    status_note: HQ-secondary (beyond Level 3)

dimensions:
  flight_envelope:
    levels: [NFE, OFE, LFE]
    order: most favourable first
    definitions:
      NFE: 'normal flight envelope: routine operational and/or prescribed conditions'
      OFE: 'operational flight envelope: associated with warning onset'
      LFE: 'limit flight envelope: associated with aircraft design limits or protection limits'
    source: >-
      SC-VTOL VTOL.2000(b)(5)-(7) via EAR_SC_definitions; VTOL.2110 requires each envelope per
      flight configuration for the most adverse conditions
    status: sourced
    status_note: MOC-VTOL.2135-secondary gives confidence high
  atmospheric_disturbance:
    levels: [light, moderate, severe]
    order: most favourable first
    numeric_definition: null
    note: >-
      MOC VTOL.2135 (as quoted secondarily): 'The exact values of the gusts are currently not
      defined for each AD level.' Any numbers are an applicant assumption.
    source: MOC_quotes_secondary (MOC VTOL.2135 quoted in public eVTOL sizing-tool files)
    status: provisional
    status_note: the level names come from the cruise table; no numbers are defined
    example_assumption_unverified:
      model: MIL-F-8785C / MIL-HDBK-1797 low-altitude turbulence
      w20_kt:
        light: 15
        moderate: 30
        severe: 45
      sigma_w: ~0.1*W20
      status: illustrative
      status_note: >-
        unverified applicant assumption (MOC-VTOL.2135-secondary: confidence low); MOC VTOL.2135 defines no
        gust values for the disturbance levels. Not a regulatory value.
    not_to_confuse_with: >-
      MOC VTOL.2215(f) structural discrete gusts 9.14 / 15.24 / 20.12 m/s (Category Enhanced) -
      loads MOC, not 2135 (secondary source)
  failure_condition:
    levels: [nominal, probable_remote, extremely_remote]
    order: most favourable first
    not_rated: extremely_improbable
    source: the rows of the cruise table (PoliMi-eVTOL Figure 1, after MOC VTOL.2135)
    status: provisional
    status_note: row names as printed in the reproduction of the cruise table
    probability_bands_per_fh_unverified:
      probable: '>1e-5'
      remote: 1e-5..1e-7
      extremely_remote: 1e-7..1e-9
      extremely_improbable: <1e-9
      status: provisional
      status_note: generic 1309 practice, not re-read for SC-VTOL (MOC-VTOL.2135-secondary confidence low)

notes:
  NOTE1:
    text: >-
      transient condition; a better rating is expected when the disturbance level decreases, and
      better ratings must be shown in the more favourable envelopes, reached quickly and without
      exceptional piloting skill
    semantics:
      # the minimum rating of the cell applies to a transient condition
      transient: true
      # "better ratings must be shown in the more favourable envelopes": the cells of the same
      # failure condition and disturbance in every more favourable envelope must comply with
      # their own minimum rating (each better than this cell's in the cruise table)
      more_favourable_envelopes_must_comply: true
      # "a better rating is expected when the disturbance level decreases": reported, not gated
      better_rating_expected_at_lower_disturbance: true
      # what predicted-HQ criteria cannot show
      open_items:
        - >-
          the more favourable envelope is reached quickly and without exceptional piloting skill
          (piloted evaluation; not shown by predicted-HQ criteria)
  NOTE2:
    text: >-
      combination whose probability may be below extremely improbable and is then not
      considered; if its probability is greater than extremely improbable the minimum rating is
      CON
    semantics:
      not_considered_when_extremely_improbable: true
      minimum_rating_otherwise: CON

phases:
  cruise:
    label: 'Phase of flight: CRUISE (Example)'
    provenance: >-
      PoliMi-eVTOL Figure 1 (after MOC VTOL.2135); section title confirmed in the EASA Easy
      Access Rules table of contents
    layout: >-
      columns are atmospheric disturbance (light, moderate, severe), each split into flight
      envelope (NFE, OFE, LFE); rows are failure conditions
    status: provisional
    status_note: >-
      A reproduction (PoliMi-eVTOL Figure 1) of the example table of MOC VTOL.2135, not re-read
      in the MOC itself; the MOC labels it an example. Results that use it are marked.
    cells:  # cells[failure_condition][atmospheric_disturbance][flight_envelope]
      nominal:
        light:
          NFE: {rating: SAT}
          OFE: {rating: SAT}
          LFE: {rating: SAT}
        moderate:
          NFE: {rating: SAT}
          OFE: {rating: SAT}
          LFE: {rating: ADQ, notes: [NOTE1]}
        severe:
          NFE: {rating: SAT}
          OFE: {rating: ADQ, notes: [NOTE1]}
          LFE: {rating: CON, notes: [NOTE1]}
      probable_remote:
        light:
          NFE: {rating: SAT}
          OFE: {rating: SAT}
          LFE: {rating: SAT}
        moderate:
          NFE: {rating: SAT}
          OFE: {rating: ADQ, notes: [NOTE1]}
          LFE: {rating: CON, notes: [NOTE1]}
        severe:
          NFE: {rating: ADQ}
          OFE: {rating: CON, notes: [NOTE1]}
          LFE: {rating: CON, notes: [NOTE1]}
      extremely_remote:
        light:
          NFE: {rating: SAT}
          OFE: {rating: ADQ}
          LFE: {rating: CON}
        moderate:
          NFE: {rating: ADQ}
          OFE: {rating: CON, notes: [NOTE1]}
          LFE: {notes: [NOTE2]}
        severe:
          NFE: {rating: CON}
          OFE: {notes: [NOTE2]}
          LFE: {notes: [NOTE2]}
