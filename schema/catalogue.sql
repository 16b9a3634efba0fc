-- pocsynth catalogue schema, version 6 (documented in schema/README.md).
-- Version 2: dof, t, r, label and the query key hold the finite mobility
-- (design.md section 7); the column motion holds its class and the
-- first-order figures. Version 3: the column actuation holds the valid
-- actuation schemes. Version 4: the operation mode of the declared relations
-- (motion bits 19-20). Version 5: the degenerate geometry of every mobile row
-- (motion bits 18-22; the rarer flags move to 23-25), so that the default
-- listing (the view column listed)
-- is decided when the row is written. Version 6: every figure is the declared
-- topology's (the loop closure with the declared relations), the closure's
-- own motion where it differs beside it (motion bits 26-35). An older
-- catalogue is refused, never misread.
--
-- This file is embedded in the program at build time and executed as one
-- script on a new catalogue; every statement is idempotent (IF NOT EXISTS,
-- INSERT OR IGNORE), so running it again only recreates what is missing.
-- Mechanism rows are compact: an id, a reference to their legs and one
-- bit-packed INTEGER `code`; the views below unpack it (mechanisms_unpacked)
-- and add readable notation (mechanisms_readable).

CREATE TABLE IF NOT EXISTS meta (
  key   TEXT PRIMARY KEY,
  value NOT NULL
) WITHOUT ROWID;
INSERT OR IGNORE INTO meta (key, value) VALUES ('schema_version', 7);

-- Base/platform arrangement presets (mechanism-format.md section 4); the id
-- is the value stored in mechanisms.code.
CREATE TABLE IF NOT EXISTS arrangements (
  id   INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
);
INSERT OR IGNORE INTO arrangements (id, name) VALUES
  (0, 'general'), (1, 'parallel'), (2, 'coplanar'), (3, 'concurrent'),
  (4, 'orthogonal');

-- Outcome of the POC rules and of the numeric screw check (tier-3 data).
CREATE TABLE IF NOT EXISTS poc_statuses (
  id   INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
);
INSERT OR IGNORE INTO poc_statuses (id, name) VALUES
  (0, 'decided'), (1, 'degenerate-leg'), (2, 'undecided-geometry');
CREATE TABLE IF NOT EXISTS numeric_statuses (
  id   INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
);
INSERT OR IGNORE INTO numeric_statuses (id, name) VALUES
  (0, 'ok'), (1, 'ambiguous-rank'), (2, 'no-generic-geometry'),
  (3, 'walk-failed');

-- Finite-mobility class of the reference configuration (design.md section
-- 7): regular (the first-order result is the finite one), shaky (the
-- first-order DOF exceeds the finite DOF at regular configurations too),
-- singular (the reference configuration is a singularity of the motion).
CREATE TABLE IF NOT EXISTS mobility_classes (
  id   INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
);
INSERT OR IGNORE INTO mobility_classes (id, name) VALUES
  (0, 'regular'), (1, 'shaky'), (2, 'singular');

-- Degenerate geometry a designer would not build (engine/analysis/degenerate_geometry.h):
-- joints of different legs on one line, S/U centres of different legs at one
-- point, a leg of prismatic joints only, joints that never move.
CREATE TABLE IF NOT EXISTS degeneracy_kinds (
  id   INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
);
INSERT OR IGNORE INTO degeneracy_kinds (id, name) VALUES
  (0, 'coaxial-joints'), (1, 'coincident-centres'), (2, 'prismatic-leg'),
  (3, 'idle-joints');

-- The driven joints of one leg in the compact scheme form: mask bit j is
-- joint j + 1; "1", "1+3", "-" for none. The views write a best scheme leg
-- by leg from it ("1/1/1", "3/3/-/3").
CREATE TABLE IF NOT EXISTS scheme_legs (
  mask INTEGER PRIMARY KEY,
  text TEXT NOT NULL
);
INSERT OR IGNORE INTO scheme_legs (mask, text)
WITH RECURSIVE masks (mask) AS (SELECT 0 UNION ALL SELECT mask + 1 FROM masks WHERE mask < 63)
SELECT mask, CASE WHEN mask = 0 THEN '-' ELSE
  rtrim(CASE WHEN mask & 1 THEN '1+' ELSE '' END || CASE WHEN mask & 2 THEN '2+' ELSE '' END ||
        CASE WHEN mask & 4 THEN '3+' ELSE '' END || CASE WHEN mask & 8 THEN '4+' ELSE '' END ||
        CASE WHEN mask & 16 THEN '5+' ELSE '' END || CASE WHEN mask & 32 THEN '6+' ELSE '' END,
        '+') END
FROM masks;

-- One row per distinct leg. `matrix` is the closed ordered topology matrix
-- as compact JSON ("[[8,1],[1,9]]"), the leg's identity; `chain` is its
-- canonical chain notation; t, r its own POC; leg_invariant is 1 when every
-- relation survives the leg's own motion (design.md section 3).
CREATE TABLE IF NOT EXISTS legs (
  id            INTEGER PRIMARY KEY,
  joints        INTEGER NOT NULL CHECK (joints BETWEEN 1 AND 6),
  matrix        TEXT NOT NULL UNIQUE,
  chain         TEXT NOT NULL,
  t             INTEGER NOT NULL CHECK (t BETWEEN 0 AND 3),
  r             INTEGER NOT NULL CHECK (r BETWEEN 0 AND 3),
  leg_invariant INTEGER NOT NULL CHECK (leg_invariant IN (0, 1)),
  label TEXT AS (CASE WHEN t = 0 AND r = 0 THEN '0' ELSE
                   CASE WHEN t > 0 THEN t || 'T' ELSE '' END ||
                   CASE WHEN r > 0 THEN r || 'R' ELSE '' END END) VIRTUAL
);

-- The ordered legs of a mechanism whose legs are not all the same leg:
-- `legs` is a JSON array of leg ids, leg 1 first ("[7,7,7,12]");
-- `notation` writes runs of the same leg once with their count,
-- "R_|_R-P-R*R*R x3 + R_|_R_|_P" (written by the program with the set).
CREATE TABLE IF NOT EXISTS leg_sets (
  id       INTEGER PRIMARY KEY,
  legs     TEXT NOT NULL UNIQUE,
  notation TEXT NOT NULL,
  k        INTEGER AS (json_array_length(legs)) VIRTUAL
);

-- One row per stored mechanism: an id, a leg reference and one packed
-- integer. The view mechanisms_unpacked below has every field as a column.
--
-- leg_ref > 0: the mechanism has k copies of leg legs.id = leg_ref;
-- leg_ref < 0: its legs are leg_sets.id = -leg_ref.
--
-- code, bit 0 = least significant (fields that are usually zero sit in the
-- high bits, so that a typical row's code takes 6 bytes):
--   bits  0-2   k               number of legs, 1..6
--   bits  3-8   joints          total joints of the k legs, 1..36
--   bits  9-10  r               platform rotations, 0..3      (finite)
--   bits 11-12  t               platform translations, 0..3   (finite)
--               -> poc_key = bits 0-12 = t*2048 + r*512 + joints*8 + k
--   bits 13-17  dof             finite DOF, 0..31: the local dimension of
--                               the configuration space; eq. (5) where the
--                               reference configuration is regular
--   bits 18-20  base            arrangements.id
--   bits 21-23  platform        arrangements.id
--   bits 24-25  status          poc_statuses.id
--   bit  26     checked         1 when the numeric check was run
--   bits 27-28  numeric_status  numeric_statuses.id       (0 unless checked)
--   bit  29     full_cycle      mobility survives a finite motion (idem)
--   bit  30     agrees          POC rules and numeric check agree  (idem)
--   bits 31-45  xi of loop j = 1..5 at bit 31 + 3(j-1), 0..6; 0 for j >= k
--               (xi are first-order counts, as eq. (6) defines them)
--   bits 46-50  (numeric dof - dof) mod 32, numeric finite DOF  (idem)
--   bits 51-52  (numeric t - t) mod 4                           (idem)
--   bits 53-54  (numeric r - r) mod 4                           (idem)
--
-- motion, the finite-mobility figures (0 for a regular row without
-- internal DOF that is not pure, which SQLite stores in no byte at all):
--   bits  0-1   mobility class  mobility_classes.id
--   bit   2     pure            the platform motion is a displacement subgroup
--   bits  3-7   (instantaneous dof - dof) mod 32   first order at the
--   bits  8-9   (instantaneous t - t) mod 4        reference configuration
--   bits 10-11  (instantaneous r - r) mod 4
--   bits 12-16  internal dof    leg motions with the platform held still
--   bit  17     compared        the two routes decided comparable finite
--                               results (numeric check rows; else 0)
--   bit  18     degeneracy checked  degenerate geometry was looked for: every
--                               row with finite dof > 0 (v5)
--   bits 19-22  degeneracy      the kinds found, bit 19 + k = degeneracy_kinds
--                               id k (0 when none, or not checked) (v5); below
--                               bit 23, so that a checked mobile row's value
--                               keeps to 3 bytes
--   bit  23     undecided       the finite analysis could not decide: dof,
--                               t, r are the first-order figures (v3; bit 18
--                               before v5)
--   bit  24     leaves mode     the loop closure alone also moves along a
--                               motion that breaks a declared relation here,
--                               while the declared topology moves (v4; bit 19
--                               before v5)
--   bit  25     breaks relations  no motion keeps the declared relations
--                               while the closure alone moves: the declared
--                               topology is rigid (dof 0), no type (v4; bit 20
--                               before v5; until v5 the figures were then the
--                               closure's motion)
--   bit  26     without relations  the closure alone moves otherwise than the
--                               declared topology; bits 27-35 say how (v6)
--   bits 27-31  dof without relations   the closure's own finite dof (v6)
--   bits 32-33  t without relations
--   bits 34-35  r without relations
--
-- Every figure above (dof, t, r, class, pure, internal dof, actuation) is the
-- declared topology's: the loop closure with the equations of every declared
-- relation (design.md section 7).
--
-- actuation, the valid actuation schemes (engine/analysis/actuation.h): NULL when not
-- checked (checked with the numeric check, so never with --verify none);
-- for k legs:
--   bit   0     undecided       1: not decided (a shaky or singular
--                               reference configuration); nothing else set
--   bit   1     mask form       the best scheme drives two joints of a leg
--   bits  2-    best scheme     by positions (mask form 0, 3k bits): leg l's
--                               driven joint position 1..6, or 0 for none,
--                               at bits 2 + 3l .. 4 + 3l; as a mask (mask
--                               form 1, 6k bits): bit 2 + 6l + j = joint
--                               j + 1 of leg l
--   next 16     schemes         valid schemes, 65535 standing for more
--
-- poc_key is the only generated column: SQLite computes every generated
-- column of a row on INSERT, and the other fields would triple the cost
-- of an insert; the view computes them on read instead.
CREATE TABLE IF NOT EXISTS mechanisms (
  id      INTEGER PRIMARY KEY,
  leg_ref INTEGER NOT NULL,
  code    INTEGER NOT NULL,
  motion  INTEGER NOT NULL DEFAULT 0,
  actuation INTEGER,
  poc_key INTEGER AS (code & 8191) VIRTUAL
);

-- The query index: platform motion, then simplest first (fewest joints, then
-- fewest legs), then id. A running enumeration drops it and finishing the
-- run builds it again in one sorted pass, which keeps inserts fast and the
-- index pages full.
CREATE INDEX IF NOT EXISTS mechanisms_by_poc ON mechanisms (poc_key);

-- Enumeration runs; a catalogue normally holds one. resume_point counts the
-- generation items fully written; it is updated in the same transaction as
-- the rows of each batch.
CREATE TABLE IF NOT EXISTS runs (
  id              INTEGER PRIMARY KEY,
  parameters      TEXT NOT NULL CHECK (json_valid(parameters)),
  program_version TEXT NOT NULL,
  started_at      TEXT NOT NULL
                  DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  finished_at     TEXT,
  resume_point    INTEGER NOT NULL DEFAULT 0 CHECK (resume_point >= 0),
  status          TEXT NOT NULL DEFAULT 'running'
                  CHECK (status IN ('running', 'finished', 'failed',
                                    'interrupted'))
);

-- Every field of a mechanism row as a column (NULL where it does not apply:
-- the loops j >= k, the numeric fields of an unchecked row).
CREATE VIEW IF NOT EXISTS mechanisms_unpacked AS
SELECT id, leg_ref,
  CASE WHEN leg_ref > 0 THEN leg_ref END AS leg,
  CASE WHEN leg_ref < 0 THEN -leg_ref END AS leg_set,
  code & 7 AS k,
  (code >> 3) & 63 AS joints,
  (code >> 11) & 3 AS t,
  (code >> 9) & 3 AS r,
  CASE WHEN (code >> 9) & 15 = 0 THEN '0' ELSE
    CASE WHEN (code >> 11) & 3 > 0 THEN ((code >> 11) & 3) || 'T' ELSE '' END ||
    CASE WHEN (code >> 9) & 3 > 0 THEN ((code >> 9) & 3) || 'R' ELSE '' END
  END AS label,
  poc_key,
  (code >> 13) & 31 AS dof,
  (code >> 18) & 7 AS base,
  (code >> 21) & 7 AS platform,
  (code >> 24) & 3 AS status,
  CASE WHEN (code & 7) > 1 THEN (code >> 31) & 7 END AS xi1,
  CASE WHEN (code & 7) > 2 THEN (code >> 34) & 7 END AS xi2,
  CASE WHEN (code & 7) > 3 THEN (code >> 37) & 7 END AS xi3,
  CASE WHEN (code & 7) > 4 THEN (code >> 40) & 7 END AS xi4,
  CASE WHEN (code & 7) > 5 THEN (code >> 43) & 7 END AS xi5,
  -- The POC method's count: 6 per independent loop minus its xi.
  6 * ((code & 7) - 1) - ((code >> 31) & 7) - ((code >> 34) & 7)
    - ((code >> 37) & 7) - ((code >> 40) & 7) - ((code >> 43) & 7)
    AS overconstraints,
  (code >> 26) & 1 AS checked,
  CASE WHEN (code >> 26) & 1 THEN (code >> 27) & 3 END AS numeric_status,
  CASE WHEN (code >> 26) & 1 THEN
    (((code >> 13) & 31) + ((code >> 46) & 31)) & 31 END AS numeric_dof,
  CASE WHEN (code >> 26) & 1 THEN
    (((code >> 11) & 3) + ((code >> 51) & 3)) & 3 END AS numeric_t,
  CASE WHEN (code >> 26) & 1 THEN
    (((code >> 9) & 3) + ((code >> 53) & 3)) & 3 END AS numeric_r,
  CASE WHEN (code >> 26) & 1 THEN (code >> 29) & 1 END AS full_cycle,
  CASE WHEN (code >> 26) & 1 THEN (code >> 30) & 1 END AS agrees,
  motion & 3 AS mobility_class,
  (((code >> 13) & 31) + ((motion >> 3) & 31)) & 31 AS instantaneous_dof,
  (((code >> 11) & 3) + ((motion >> 8) & 3)) & 3 AS instantaneous_t,
  (((code >> 9) & 3) + ((motion >> 10) & 3)) & 3 AS instantaneous_r,
  (motion >> 12) & 31 AS internal_dof,
  (motion >> 2) & 1 AS pure,
  CASE WHEN (code >> 26) & 1 THEN (motion >> 17) & 1 END AS compared,
  1 - ((motion >> 23) & 1) AS finite_decided,
  (motion >> 24) & 1 AS leaves_mode,
  1 - ((motion >> 25) & 1) AS keeps_relations,
  CASE WHEN (motion >> 26) & 1 THEN (motion >> 27) & 31 END AS dof_without_relations,
  CASE WHEN (motion >> 26) & 1 THEN (motion >> 32) & 3 END AS t_without_relations,
  CASE WHEN (motion >> 26) & 1 THEN (motion >> 34) & 3 END AS r_without_relations,
  -- The closure's own motion type where it differs ("3R"), NULL elsewhere.
  CASE WHEN (motion >> 26) & 1 THEN
    CASE WHEN (motion >> 32) & 15 = 0 THEN '0' ELSE
      CASE WHEN (motion >> 32) & 3 > 0 THEN ((motion >> 32) & 3) || 'T' ELSE '' END ||
      CASE WHEN (motion >> 34) & 3 > 0 THEN ((motion >> 34) & 3) || 'R' ELSE '' END
    END
  END AS label_without_relations,
  (motion >> 18) & 1 AS degeneracy_checked,
  -- The kinds of degenerate geometry found as a mask (bit k = degeneracy_kinds
  -- id k); NULL when not looked for (rigid rows).
  CASE WHEN (motion >> 18) & 1 THEN (motion >> 19) & 15 END AS degeneracy,
  -- The default listing of `pocsynth query`: a declared topology that some
  -- motion keeps, mobile (finite dof > 0), of a generic geometry (status not
  -- undecided-geometry, v7), decided, regular, free of
  -- degenerate geometry; hidden_reason is the first of these that fails
  -- (engine::MechanismSummary::Listing).
  CASE WHEN (motion >> 25) & 1 THEN 'relations-not-kept'
       WHEN (code >> 13) & 31 = 0 THEN 'rigid'
       WHEN (code >> 24) & 3 = 2 THEN 'undecided-geometry'
       WHEN (motion >> 23) & 1 THEN 'undecided'
       WHEN motion & 3 <> 0 THEN 'not-regular'
       WHEN (motion >> 19) & 15 <> 0 THEN 'degenerate'
  END AS hidden_reason,
  CASE WHEN actuation IS NULL THEN 'not checked'
       WHEN actuation & 1 THEN 'undecided' ELSE 'decided' END AS actuation_status,
  CASE WHEN actuation & 1 = 0 THEN
    (actuation >> (2 + (CASE WHEN actuation & 2 THEN 6 ELSE 3 END) * (code & 7))) & 65535
  END AS schemes,
  -- The best scheme as a mask (bit 6l + j = joint j + 1 of leg l) whatever
  -- its stored form; NULL when there is none.
  CASE WHEN actuation & 1 = 0 AND
            (actuation >> (2 + (CASE WHEN actuation & 2 THEN 6 ELSE 3 END) * (code & 7)))
              & 65535 > 0 THEN
    CASE WHEN actuation & 2 THEN (actuation >> 2) & ((1 << (6 * (code & 7))) - 1) ELSE
      (SELECT sum(CASE WHEN (actuation >> (2 + 3 * p.leg)) & 7 > 0
                       THEN 1 << (6 * p.leg + ((actuation >> (2 + 3 * p.leg)) & 7) - 1)
                       ELSE 0 END)
       FROM (SELECT 0 AS leg UNION ALL SELECT 1 UNION ALL SELECT 2 UNION ALL SELECT 3
             UNION ALL SELECT 4 UNION ALL SELECT 5) AS p
       WHERE p.leg < (code & 7)) END
  END AS best_scheme_mask,
  -- The best scheme drives first joints only (motors on the base); NULL
  -- where the actuation was not decided.
  CASE WHEN actuation & 1 = 0 THEN
    (actuation >> (2 + (CASE WHEN actuation & 2 THEN 6 ELSE 3 END) * (code & 7))) & 65535 > 0
    AND CASE WHEN actuation & 2
             THEN ((actuation >> 2) & ((1 << (6 * (code & 7))) - 1) & ~1090785345) = 0
             ELSE ((actuation >> 2) & ((1 << (3 * (code & 7))) - 1) & 224694) = 0 END END
    AS base_actuated
FROM mechanisms;

-- Every (mechanism, position, leg) triple, position 1 = leg 1: join it with
-- legs to see each mechanism's legs whatever the kind of leg_ref.
CREATE VIEW IF NOT EXISTS mechanism_legs (mechanism, position, leg) AS
WITH positions (position) AS (VALUES (1), (2), (3), (4), (5), (6))
SELECT m.id, p.position, m.leg_ref
FROM mechanisms AS m JOIN positions AS p ON p.position <= (m.code & 7)
WHERE m.leg_ref > 0
UNION ALL
SELECT m.id, j.key + 1, j.value
FROM mechanisms AS m JOIN leg_sets AS s ON s.id = -m.leg_ref,
     json_each(s.legs) AS j
WHERE m.leg_ref < 0;

-- The readable catalogue: the notation ("3-R||R||R||P, base coplanar",
-- "U-P-S x3 + R_|_R_|_P"; base and platform named when not general) can be
-- pasted into `pocsynth analyze --leg`.
CREATE VIEW IF NOT EXISTS mechanisms_readable AS
SELECT m.id,
       CASE WHEN m.leg_ref > 0
            THEN CASE WHEN m.k > 1 THEN m.k || '-' ELSE '' END || l.chain
            ELSE s.notation END
       || CASE WHEN m.base <> 0 THEN ', base ' || b.name ELSE '' END
       || CASE WHEN m.platform <> 0 THEN ', platform ' || p.name ELSE '' END
         AS notation,
       m.k AS legs, m.joints, m.dof, m.t, m.r, m.label,
       b.name AS base, p.name AS platform,
       m.xi1, m.xi2, m.xi3, m.xi4, m.xi5, m.overconstraints,
       ps.name AS status,
       m.numeric_dof, m.numeric_t, m.numeric_r, m.full_cycle, m.agrees,
       ns.name AS numeric_status, m.poc_key,
       mc.name AS mobility_class, m.instantaneous_dof, m.instantaneous_t,
       m.instantaneous_r, m.internal_dof, m.pure, m.compared, m.finite_decided,
       m.leaves_mode, m.keeps_relations, m.dof_without_relations, m.label_without_relations,
       m.actuation_status, m.schemes,
       -- "1/1/1": per leg its driven joints, legs joined by '/'.
       CASE WHEN m.best_scheme_mask IS NOT NULL THEN
         (SELECT text FROM scheme_legs WHERE mask = m.best_scheme_mask & 63)
         || CASE WHEN m.k > 1 THEN '/' || (SELECT text FROM scheme_legs
              WHERE mask = (m.best_scheme_mask >> 6) & 63) ELSE '' END
         || CASE WHEN m.k > 2 THEN '/' || (SELECT text FROM scheme_legs
              WHERE mask = (m.best_scheme_mask >> 12) & 63) ELSE '' END
         || CASE WHEN m.k > 3 THEN '/' || (SELECT text FROM scheme_legs
              WHERE mask = (m.best_scheme_mask >> 18) & 63) ELSE '' END
         || CASE WHEN m.k > 4 THEN '/' || (SELECT text FROM scheme_legs
              WHERE mask = (m.best_scheme_mask >> 24) & 63) ELSE '' END
         || CASE WHEN m.k > 5 THEN '/' || (SELECT text FROM scheme_legs
              WHERE mask = (m.best_scheme_mask >> 30) & 63) ELSE '' END
       END AS best_scheme,
       m.base_actuated,
       m.hidden_reason IS NULL AS listed, m.hidden_reason,
       -- The degenerate geometry found, "coaxial-joints, idle-joints"; 'none',
       -- or NULL where it was not looked for (rigid rows).
       CASE WHEN m.degeneracy = 0 THEN 'none' WHEN m.degeneracy > 0 THEN
         (SELECT group_concat(name, ', ') FROM
            (SELECT name FROM degeneracy_kinds WHERE (m.degeneracy >> id) & 1 ORDER BY id))
       END AS degeneracy
FROM mechanisms_unpacked AS m
LEFT JOIN legs AS l ON l.id = m.leg_ref
LEFT JOIN leg_sets AS s ON s.id = -m.leg_ref
LEFT JOIN arrangements AS b ON b.id = m.base
LEFT JOIN arrangements AS p ON p.id = m.platform
LEFT JOIN poc_statuses AS ps ON ps.id = m.status
LEFT JOIN numeric_statuses AS ns ON ns.id = m.numeric_status
LEFT JOIN mobility_classes AS mc ON mc.id = m.mobility_class;

-- Mechanisms per finite platform motion, read from the query
-- index alone (a full-table GROUP BY on 10 M rows takes seconds; this, about
-- half a second).
CREATE VIEW IF NOT EXISTS label_counts (t, r, label, mechanisms) AS
SELECT motion >> 2, motion & 3,
       CASE WHEN motion = 0 THEN '0' ELSE
         CASE WHEN motion >> 2 > 0 THEN (motion >> 2) || 'T' ELSE '' END ||
         CASE WHEN motion & 3 > 0 THEN (motion & 3) || 'R' ELSE '' END END,
       sum(n)
FROM (SELECT poc_key >> 9 AS motion, count(*) AS n
      FROM mechanisms GROUP BY poc_key)
GROUP BY motion;
