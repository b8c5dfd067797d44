#include "evosun/store/run_store.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "common/app.hpp"
#include "evosun/store/checkpoint.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/io/net_proto.hpp"

namespace evosun {
namespace {

constexpr int kSchemaVersion = 1;

constexpr const char* kSchema = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE events (id INTEGER PRIMARY KEY, time TEXT NOT NULL, generation INTEGER NOT NULL,
                     kind TEXT NOT NULL, text TEXT NOT NULL);
CREATE TABLE config_changes (id INTEGER PRIMARY KEY, time TEXT NOT NULL, generation INTEGER NOT NULL,
                             what TEXT NOT NULL);
CREATE TABLE generations (generation INTEGER PRIMARY KEY, evaluations INTEGER NOT NULL,
                          wall_time_s REAL NOT NULL);
CREATE TABLE population_stats (generation INTEGER NOT NULL REFERENCES generations(generation),
                               population TEXT NOT NULL, size INTEGER NOT NULL,
                               best REAL NOT NULL, best_system REAL NOT NULL,
                               mean REAL NOT NULL, mean_system REAL NOT NULL,
                               best_id INTEGER NOT NULL, best_hidden INTEGER NOT NULL,
                               best_synapses INTEGER NOT NULL, next_size INTEGER NOT NULL,
                               PRIMARY KEY (generation, population));
CREATE TABLE networks (population TEXT NOT NULL, id INTEGER NOT NULL, parent INTEGER NOT NULL,
                       born INTEGER NOT NULL, network TEXT NOT NULL, PRIMARY KEY (population, id));
CREATE TABLE evaluations (generation INTEGER NOT NULL, population TEXT NOT NULL, id INTEGER NOT NULL,
                          age INTEGER NOT NULL, fitness REAL, system_fitness REAL,
                          PRIMARY KEY (generation, population, id));
CREATE TABLE tasks (generation INTEGER NOT NULL, task_id INTEGER NOT NULL, members TEXT NOT NULL,
                    trial INTEGER NOT NULL, seed INTEGER NOT NULL, fitness REAL NOT NULL,
                    status TEXT NOT NULL, terms TEXT NOT NULL, ticks INTEGER NOT NULL,
                    worker TEXT NOT NULL, PRIMARY KEY (generation, task_id));
CREATE TABLE checkpoint (slot INTEGER PRIMARY KEY CHECK (slot = 0), generation INTEGER NOT NULL,
                         state BLOB NOT NULL);
)sql";

std::string now_text() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string opt_text(const std::optional<std::uint64_t>& v) { return v ? std::to_string(*v) : ""; }
std::string opt_text(const std::optional<double>& v) {
  if (!v) return "";
  std::ostringstream ss;
  ss.precision(17);
  ss << *v;
  return ss.str();
}

void put_meta(sql::Db& db, const std::string& key, const std::string& value) {
  sql::Statement s(db, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)");
  s.bind(1, key).bind(2, value).run();
}

void write_record(sql::Db& db, const RunRecord& r) {
  put_meta(db, "run_id", r.run_id);
  put_meta(db, "experiment_path", r.experiment_path);
  put_meta(db, "experiment_yaml", r.experiment_yaml);
  put_meta(db, "seed", std::to_string(r.seed));
  put_meta(db, "workers", std::to_string(r.workers));
  put_meta(db, "budget_generations", opt_text(r.generations));
  put_meta(db, "budget_evaluations", opt_text(r.evaluations));
  put_meta(db, "budget_time_s", opt_text(r.time_s));
  put_meta(db, "command_line", r.command_line);
}

}  // namespace

RunStore RunStore::create(const std::filesystem::path& dir, const RunRecord& record) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw isee::InputError("cannot create run directory '" + dir.string() + "': " + ec.message());
  const auto path = dir / "run.db";
  if (std::filesystem::exists(path))
    throw isee::InputError("'" + dir.string() + "' already holds a run (run.db); continue it with `isee resume " +
                           dir.string() + "` or choose another --run-dir");
  sql::Db db(path, true);
  sql::Transaction tx(db);
  db.exec(kSchema);
  put_meta(db, "schema_version", std::to_string(kSchemaVersion));
  put_meta(db, "created", now_text());
  write_record(db, record);
  tx.commit();
  return RunStore(std::move(db), record);
}

RunStore RunStore::open(const std::filesystem::path& dir) {
  const auto path = dir / "run.db";
  if (!std::filesystem::exists(path)) throw isee::InputError("'" + dir.string() + "' holds no run (no run.db)");
  sql::Db db(path, false);
  std::map<std::string, std::string> meta;
  {
    sql::Statement s(db, "SELECT key, value FROM meta");
    while (s.step()) meta[s.text(0)] = s.text(1);
  }
  if (meta["schema_version"] != std::to_string(kSchemaVersion))
    throw isee::InputError("'" + path.string() + "' has schema version '" + meta["schema_version"] + "', expected " +
                           std::to_string(kSchemaVersion));
  RunRecord r;
  r.run_id = meta["run_id"];
  r.experiment_path = meta["experiment_path"];
  r.experiment_yaml = meta["experiment_yaml"];
  r.seed = std::stoull(meta["seed"]);
  r.workers = static_cast<unsigned>(std::stoul(meta["workers"]));
  if (!meta["budget_generations"].empty()) r.generations = std::stoull(meta["budget_generations"]);
  if (!meta["budget_evaluations"].empty()) r.evaluations = std::stoull(meta["budget_evaluations"]);
  if (!meta["budget_time_s"].empty()) r.time_s = std::stod(meta["budget_time_s"]);
  r.command_line = meta["command_line"];
  return RunStore(std::move(db), r);
}

void RunStore::update_budget(const RunRecord& record) {
  sql::Transaction tx(db_);
  write_record(db_, record);
  tx.commit();
  record_ = record;
}

void RunStore::add_event(std::uint64_t generation, const std::string& kind, const std::string& text) {
  sql::Statement s(db_, "INSERT INTO events(time, generation, kind, text) VALUES (?, ?, ?, ?)");
  s.bind(1, now_text()).bind(2, static_cast<std::int64_t>(generation)).bind(3, kind).bind(4, text).run();
}

void RunStore::add_config_change(std::uint64_t generation, const std::string& what) {
  sql::Statement s(db_, "INSERT INTO config_changes(time, generation, what) VALUES (?, ?, ?)");
  s.bind(1, now_text()).bind(2, static_cast<std::int64_t>(generation)).bind(3, what).run();
}

namespace {

// A test-only fault point: ISEE_FAULT_KILL_IN_COMMIT=G kills the process (SIGKILL) inside the
// transaction that saves generation G, after every row of it is written and before the commit,
// so a test can show that a kill there loses that generation's work and nothing else.
void fault_point_in_commit(std::uint64_t generation) {
  static const char* at = std::getenv("ISEE_FAULT_KILL_IN_COMMIT");
  if (at != nullptr && std::to_string(generation) == at) std::raise(SIGKILL);
}

}  // namespace

void RunStore::save_initial(const EvolutionState& state) {
  sql::Transaction tx(db_);
  sql::Statement s(db_, "INSERT OR REPLACE INTO checkpoint(slot, generation, state) VALUES (0, ?, ?)");
  s.bind(1, static_cast<std::int64_t>(state.generation)).bind_blob(2, encode_checkpoint(state)).run();
  tx.commit();
}

void RunStore::save_generation(const GenerationStats& stats, const std::vector<TaskRecord>& tasks,
                               const EvolutionState& next, double wall_time_s) {
  const auto g = static_cast<std::int64_t>(stats.generation);
  sql::Transaction tx(db_);
  sql::Statement(db_, "INSERT INTO generations(generation, evaluations, wall_time_s) VALUES (?, ?, ?)")
      .bind(1, g)
      .bind(2, static_cast<std::int64_t>(tasks.size()))
      .bind(3, wall_time_s)
      .run();
  sql::Statement ps(db_,
                    "INSERT INTO population_stats(generation, population, size, best, best_system, mean, mean_system, "
                    "best_id, best_hidden, best_synapses, next_size) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
  for (const auto& p : stats.populations) {
    ps.bind(1, g)
        .bind(2, p.name)
        .bind(3, static_cast<std::int64_t>(p.size))
        .bind(4, p.best.fitness.value_or(0.0))
        .bind(5, p.best.system_fitness.value_or(0.0))
        .bind(6, p.mean_fitness)
        .bind(7, p.mean_system_fitness)
        .bind(8, static_cast<std::int64_t>(p.best.id))
        .bind(9, static_cast<std::int64_t>(p.best_hidden))
        .bind(10, static_cast<std::int64_t>(p.best_synapses))
        .bind(11, static_cast<std::int64_t>(p.next_size))
        .run();
  }
  sql::Statement net(db_, "INSERT OR IGNORE INTO networks(population, id, parent, born, network) VALUES (?,?,?,?,?)");
  sql::Statement ev(db_,
                    "INSERT INTO evaluations(generation, population, id, age, fitness, system_fitness) "
                    "VALUES (?,?,?,?,?,?)");
  for (const auto& pop : stats.evaluated) {
    for (const auto& m : pop.members) {
      net.bind(1, pop.name)
          .bind(2, static_cast<std::int64_t>(m.id))
          .bind(3, static_cast<std::int64_t>(m.parent))
          .bind(4, static_cast<std::int64_t>(m.born))
          .bind(5, hinton::net_to_json(m.genome))
          .run();
      ev.bind(1, g)
          .bind(2, pop.name)
          .bind(3, static_cast<std::int64_t>(m.id))
          .bind(4, static_cast<std::int64_t>(m.age))
          .bind(5, m.fitness)
          .bind(6, m.system_fitness)
          .run();
    }
  }
  sql::Statement ts(db_,
                    "INSERT INTO tasks(generation, task_id, members, trial, seed, fitness, status, terms, ticks, "
                    "worker) VALUES (?,?,?,?,?,?,?,?,?,?)");
  for (const auto& t : tasks) {
    ts.bind(1, g)
        .bind(2, static_cast<std::int64_t>(t.task_id))
        .bind(3, t.members)
        .bind(4, static_cast<std::int64_t>(t.trial))
        .bind(5, static_cast<std::int64_t>(t.seed))
        .bind(6, t.fitness)
        .bind(7, t.status)
        .bind(8, t.terms_json)
        .bind(9, static_cast<std::int64_t>(t.ticks))
        .bind(10, t.worker)
        .run();
  }
  sql::Statement(db_, "INSERT OR REPLACE INTO checkpoint(slot, generation, state) VALUES (0, ?, ?)")
      .bind(1, static_cast<std::int64_t>(next.generation))
      .bind_blob(2, encode_checkpoint(next))
      .run();
  fault_point_in_commit(stats.generation);
  tx.commit();
}

std::optional<EvolutionState> RunStore::load_checkpoint() {
  sql::Statement s(db_, "SELECT state FROM checkpoint WHERE slot = 0");
  if (!s.step()) return std::nullopt;
  return decode_checkpoint(s.blob(0));
}

std::vector<GenerationRow> RunStore::generations() {
  std::vector<GenerationRow> rows;
  sql::Statement g(db_, "SELECT generation, evaluations, wall_time_s FROM generations ORDER BY generation");
  while (g.step())
    rows.push_back(
        GenerationRow{static_cast<std::uint64_t>(g.int64(0)), {}, g.real(2), static_cast<std::uint64_t>(g.int64(1))});
  sql::Statement p(db_,
                   "SELECT generation, population, size, best, best_system, mean, mean_system, best_id, best_hidden, "
                   "best_synapses, next_size FROM population_stats ORDER BY generation, rowid");
  std::size_t k = 0;
  while (p.step()) {
    const auto gen = static_cast<std::uint64_t>(p.int64(0));
    while (k < rows.size() && rows[k].index < gen) ++k;
    if (k == rows.size() || rows[k].index != gen) continue;
    rows[k].populations.push_back(
        PopulationRow{p.text(1), static_cast<std::uint64_t>(p.int64(2)), p.real(3), p.real(4), p.real(5), p.real(6),
                      static_cast<std::uint64_t>(p.int64(7)), static_cast<std::uint64_t>(p.int64(8)),
                      static_cast<std::uint64_t>(p.int64(9)), static_cast<std::uint64_t>(p.int64(10))});
  }
  return rows;
}

std::uint64_t RunStore::evaluations_done() {
  sql::Statement s(db_, "SELECT COALESCE(SUM(evaluations), 0) FROM generations");
  s.step();
  return static_cast<std::uint64_t>(s.int64(0));
}

double RunStore::best_task_fitness() {
  sql::Statement s(db_, "SELECT COUNT(*), COALESCE(MAX(fitness), 0) FROM tasks");
  s.step();
  return s.int64(0) == 0 ? -std::numeric_limits<double>::infinity() : s.real(1);
}

std::map<std::string, std::uint64_t> RunStore::event_counts() {
  std::map<std::string, std::uint64_t> out;
  sql::Statement s(db_, "SELECT kind, COUNT(*) FROM events GROUP BY kind");
  while (s.step()) out[s.text(0)] = static_cast<std::uint64_t>(s.int64(1));
  return out;
}

std::vector<EventRow> RunStore::events(std::size_t limit) {
  std::vector<EventRow> out;
  sql::Statement s(
      db_, "SELECT time, generation, kind, text FROM (SELECT * FROM events ORDER BY id DESC LIMIT ?1) ORDER BY id");
  s.bind(1, static_cast<std::int64_t>(limit));
  while (s.step()) out.push_back({s.text(0), static_cast<std::uint64_t>(s.int64(1)), s.text(2), s.text(3)});
  return out;
}

std::map<std::uint64_t, std::map<std::string, std::vector<double>>> RunStore::member_fitness() {
  std::map<std::uint64_t, std::map<std::string, std::vector<double>>> out;
  sql::Statement s(db_,
                   "SELECT generation, population, fitness FROM evaluations WHERE fitness IS NOT NULL ORDER BY "
                   "generation, population, id");
  while (s.step()) out[static_cast<std::uint64_t>(s.int64(0))][s.text(1)].push_back(s.real(2));
  return out;
}

std::map<std::uint64_t, std::uint64_t> RunStore::workers_per_generation() {
  std::map<std::uint64_t, std::uint64_t> out;
  sql::Statement s(db_, "SELECT generation, COUNT(DISTINCT worker) FROM tasks GROUP BY generation");
  while (s.step()) out[static_cast<std::uint64_t>(s.int64(0))] = static_cast<std::uint64_t>(s.int64(1));
  return out;
}

std::vector<std::pair<std::uint64_t, std::string>> RunStore::config_changes() {
  std::vector<std::pair<std::uint64_t, std::string>> out;
  sql::Statement s(db_, "SELECT generation, what FROM config_changes ORDER BY id");
  while (s.step()) out.emplace_back(static_cast<std::uint64_t>(s.int64(0)), s.text(1));
  return out;
}

std::vector<TaskRecord> RunStore::tasks(std::uint64_t generation) {
  std::vector<TaskRecord> out;
  sql::Statement s(db_,
                   "SELECT task_id, members, trial, seed, fitness, status, terms, ticks, worker FROM tasks "
                   "WHERE generation = ? ORDER BY task_id");
  s.bind(1, static_cast<std::int64_t>(generation));
  while (s.step())
    out.push_back(TaskRecord{static_cast<std::uint64_t>(s.int64(0)), s.text(1), static_cast<std::uint32_t>(s.int64(2)),
                             static_cast<std::uint64_t>(s.int64(3)), s.real(4), s.text(5), s.text(6),
                             static_cast<std::uint64_t>(s.int64(7)), s.text(8)});
  return out;
}

std::optional<hinton::NetSpec> RunStore::network(const std::string& population, std::uint64_t id) {
  sql::Statement s(db_, "SELECT network FROM networks WHERE population = ? AND id = ?");
  s.bind(1, population).bind(2, static_cast<std::int64_t>(id));
  if (!s.step()) return std::nullopt;
  return hinton::net_from_json(s.text(0), "run.db network " + population + "/" + std::to_string(id));
}

}  // namespace evosun
