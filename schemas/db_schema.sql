-- Campaign database schema (SQLite). Embedded into `campaign` at build time.
-- Migrations are applied in order; each block starts with a line "-- migration N: title".
-- The database records the highest applied N in table schema_version (and PRAGMA user_version).
-- Never edit an applied migration: append a new one.

-- migration 1: initial schema
CREATE TABLE IF NOT EXISTS schema_version (
  version     INTEGER NOT NULL,
  applied_at  TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS campaigns (
  name        TEXT PRIMARY KEY,
  spec_path   TEXT NOT NULL,           -- campaign spec file as submitted (absolute)
  spec_text   TEXT NOT NULL,           -- its contents at the last submit
  root        TEXT NOT NULL,           -- directory holding the run directories
  created_at  TEXT NOT NULL,
  updated_at  TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS runs (
  id            TEXT PRIMARY KEY,      -- 16 hex digits: FNV-1a 64 of canonical spec + solver version
  campaign      TEXT NOT NULL REFERENCES campaigns(name),
  idx           INTEGER NOT NULL,      -- position in the expansion
  spec          TEXT NOT NULL,         -- resolved run spec (YAML, all schema keys)
  canonical     TEXT NOT NULL,         -- the hashed text (physics keys only, sorted)
  params        TEXT NOT NULL,         -- swept keys of this run, JSON object
  solver_version TEXT NOT NULL,
  dir           TEXT NOT NULL,
  state         TEXT NOT NULL CHECK (state IN ('pending','running','done','failed','interrupted',
                                                'diverged','not_steady','cancelled')),
  reason        TEXT,                  -- last failure/divergence cause, human readable
  lease_pid     INTEGER,               -- manager pid holding the run (state running)
  lease_host    TEXT,
  lease_time    REAL,                  -- unix time of the claim / last heartbeat
  solver_pid    INTEGER,               -- child solver pid of the current attempt
  created_at    TEXT NOT NULL,
  updated_at    TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS runs_campaign_state ON runs(campaign, state);
CREATE TABLE IF NOT EXISTS attempts (
  id          INTEGER PRIMARY KEY AUTOINCREMENT,
  run_id      TEXT NOT NULL REFERENCES runs(id),
  n           INTEGER NOT NULL,         -- 1, 2, ... per run
  command     TEXT NOT NULL,            -- 'run' or 'resume'
  argv        TEXT NOT NULL,
  start_time  REAL NOT NULL,
  end_time    REAL,
  host        TEXT NOT NULL,
  manager_pid INTEGER NOT NULL,
  pid         INTEGER,                  -- solver pid
  exit_code   INTEGER,                  -- solver exit code; -N = killed by signal N
  outcome     TEXT,                     -- state the attempt left the run in
  reason      TEXT,
  stderr_tail TEXT,
  core_seconds REAL,                    -- user+system CPU of the solver process (wait4 rusage)
  wall_s      REAL,
  cell_updates REAL,                    -- the run's cumulative count at this attempt's end (progress.json)
  peak_rss_bytes REAL
);
CREATE INDEX IF NOT EXISTS attempts_run ON attempts(run_id);
CREATE TABLE IF NOT EXISTS statistics (
  run_id      TEXT NOT NULL REFERENCES runs(id),
  observable  TEXT NOT NULL,            -- series.csv column (plus derived uyz, upyz)
  mean        REAL,
  err         REAL,                     -- standard error from tau_int (Sokal)
  err_batch   REAL,                     -- batch-means standard error (cross-check)
  tau_int     REAL,                     -- integrated autocorrelation time, in samples
  window_start REAL,                    -- t (d/u_inf) where the quasi-steady window starts
  window_index INTEGER,
  n_samples   INTEGER,
  n_eff       REAL,
  flags       TEXT,                     -- comma separated: not_steady, err_mismatch, short_window
  PRIMARY KEY (run_id, observable)
);
CREATE TABLE IF NOT EXISTS cost (
  run_id        TEXT PRIMARY KEY REFERENCES runs(id),
  core_seconds  REAL,                   -- the solver's cumulative progress.json figures (the steps of the
  wall_s        REAL,                   --   result, every attempt's, orphaned ones included); without
  cell_updates  REAL,                   --   them, the attempts' sums (what each attempt's process used)
  peak_rss_bytes REAL,
  simulated     REAL,                   -- d/u_inf simulated (t at the end)
  attempts      INTEGER
);

-- migration 2: extension requests
ALTER TABLE runs ADD COLUMN duration_override REAL;  -- run.duration set by --until-error

-- migration 3: executors (local, slurm): the engine and its job id per run and attempt
ALTER TABLE runs ADD COLUMN executor TEXT;              -- engine of the current/last attempt: local, slurm
ALTER TABLE runs ADD COLUMN job_id TEXT;                -- its job id in the engine (Slurm: <array job>_<task>)
ALTER TABLE runs ADD COLUMN job_state TEXT;             -- engine state at the last look (PENDING, RUNNING, TIMEOUT, ...)
ALTER TABLE attempts ADD COLUMN executor TEXT;
ALTER TABLE attempts ADD COLUMN job_id TEXT;
ALTER TABLE campaigns ADD COLUMN executor TEXT;          -- engine of the last submit
ALTER TABLE campaigns ADD COLUMN executor_options TEXT;  -- its flags (key=value lines), reused by resume/status
