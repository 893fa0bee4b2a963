// Tables for people: the few columns that answer the question, values as `value ± error` with as
// many digits as the error supports. The full tables (queries.hpp) keep every column for CSV/JSON.
#pragma once
#include <string>
#include <vector>

#include "queries.hpp"
#include "table.hpp"

namespace slurry::pipe {

// 0.1523, 0.0021 -> "0.152 ± 0.002": the error rounded to one significant digit (two where that
// digit is 1), the value to the same decimal place; an error of 0 -> "0.1523 ± 0"; NaN error -> value.
std::string value_pm(double value, double err);

// The default `campaign results` table, built from the rows of the full one (results_table, after
// --where): run (8 characters of the id), status, the swept keys (by their last path component),
// us, upx, upyz as value ± error, n_eff of us, core_s, one short note (the reason from `v`).
Table results_view(const Table& full, const std::vector<RunView>& v);
// The legend printed under results_view: what each column is, its unit, and where the rest is.
std::string results_legend(bool tank = false);  // tank: the legend of a tank campaign's table
// The one-line note of a run: its reason when it did not finish, else its most telling flag.
std::string run_note(const RunView& r, std::size_t max_chars = 30);

// The columns named (comma-separated stable names of `full`), in that order. Throws UsageError
// naming an unknown column and the closest one.
Table select_columns(const Table& full, const std::string& columns);

// The table without those of `candidates` that are empty in every row (e.g. the Slurm job columns
// of a local campaign).
Table drop_empty_columns(const Table& t, const std::vector<std::string>& candidates);

// For a terminal: run ids cut to 8 characters (a unique prefix for `campaign show`), dotted
// column names to their last component.
Table terminal_names(Table t);

// "2 runs: 2 done" / "3 runs: 1 done, 1 not_steady, 1 failed": the counts by state, worst last.
std::string state_counts(const std::vector<RunView>& v);

// What to type next, for the states the runs are in (lines starting "next: ").
std::string status_hint(const std::string& campaign, const std::vector<RunView>& v);

// The first lines of `campaign compare`: per benchmark, how many runs agree within 2 sigma, and
// the largest deviation. The first lines of `campaign cost`: the cheapest setting on the Pareto
// front and the most accurate one.
std::string compare_headline(const Table& compare);
std::string cost_headline(const Table& cost);
// compare and cost for a terminal: value ± error, short headers.
Table compare_view(const Table& compare, const std::vector<std::string>& keys);
Table cost_view(const Table& cost);

}  // namespace slurry::pipe
