#include "footfall/scenarios/master.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace footfall::scenarios {
namespace {

struct PortName {
  std::string unit, port;
};

PortName split(const std::string& s, const char* end) {
  const std::size_t dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size())
    throw WiringError("wiring: the " + std::string(end) + " end '" + s +
                      "' is not of the form unit.port");
  return {s.substr(0, dot), s.substr(dot + 1)};
}

std::string describe(const PortInfo& p) {
  std::string s = p.type;
  if (p.size >= 0) s += "[" + std::to_string(p.size) + "]";
  if (!p.unit.empty()) s += " in " + p.unit;
  return s;
}

std::string fmt_period(double h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g s", h);
  return buf;
}

// The units by name (unique), their ports by name.
class Index {
 public:
  explicit Index(const std::vector<Unit*>& units) : units_(units) {
    for (std::size_t i = 0; i < units.size(); ++i) {
      if (units[i] == nullptr) throw WiringError("wiring: unit " + std::to_string(i) + " is null");
      if (!by_name_.emplace(units[i]->name(), i).second)
        throw WiringError("wiring: two units are named '" + units[i]->name() + "'");
    }
  }
  std::size_t unit(const std::string& name, const std::string& end) const {
    const auto it = by_name_.find(name);
    if (it == by_name_.end()) throw WiringError("wiring: " + end + ": no unit '" + name + "'");
    return it->second;
  }
  const Unit::Output& output(const PortName& p, const std::string& end) const {
    for (const Unit::Output& o : units_[unit(p.unit, end)]->outputs())
      if (o.name == p.port) return o;
    throw WiringError("wiring: " + end + ": unit '" + p.unit + "' has no output '" + p.port + "'");
  }
  std::pair<std::size_t, std::size_t> input(const PortName& p, const std::string& end) const {
    const std::size_t u = unit(p.unit, end);
    const auto& in = units_[u]->inputs();
    for (std::size_t i = 0; i < in.size(); ++i)
      if (in[i].name == p.port) return {u, i};
    throw WiringError("wiring: " + end + ": unit '" + p.unit + "' has no input '" + p.port + "'");
  }

 private:
  const std::vector<Unit*>& units_;
  std::map<std::string, std::size_t> by_name_;
};

void check_ends(const Connection& c, const Unit& from, const Unit::Output& out, const Unit& to,
                const Unit::Input& in) {
  const std::string edge = "wiring: " + c.from + " -> " + c.to + ": ";
  if (out.info.type != in.info.type || out.info.size != in.info.size)
    throw WiringError(edge + "the output is " + describe(out.info) + ", the input takes " +
                      describe(in.info));
  if (out.type != in.type)
    throw WiringError(edge + "both ends are declared " + describe(out.info) +
                      " but hold different C++ types (a unit declares its port wrongly)");
  if (out.info.unit != in.info.unit)
    throw WiringError(edge + "the output is in '" + out.info.unit + "', the input takes '" +
                      in.info.unit + "'");
  if (std::abs(from.period() - to.period()) > 1e-12 * std::abs(to.period()))
    throw WiringError(edge + "unit '" + from.name() + "' runs at " + fmt_period(from.period()) +
                      ", unit '" + to.name() + "' at " + fmt_period(to.period()) +
                      " (one grid per run)");
  if (from.is_probe())
    throw WiringError(edge + "'" + from.name() + "' is a probe (a probe's outputs feed nothing)");
  if (out.truth && !to.is_probe())
    throw WiringError(edge + "'" + c.from + "' is ground truth, and '" + to.name() +
                      "' is not a probe (only probes may read the truth)");
}

// A cycle through the units left over by Kahn's algorithm, as "a.out -> b.in, b.out -> ...".
std::string cycle_text(const std::vector<std::vector<std::pair<std::size_t, std::string>>>& next,
                       const std::vector<int>& indegree) {
  std::size_t start = 0;
  while (indegree[start] == 0) ++start;
  std::vector<int> seen(indegree.size(), -1);
  std::vector<std::string> path;
  std::size_t u = start;
  while (seen[u] < 0) {  // follow edges within the leftover set until a unit repeats
    seen[u] = static_cast<int>(path.size());
    for (const auto& [v, text] : next[u]) {
      if (indegree[v] > 0) {
        path.push_back(text);
        u = v;
        break;
      }
    }
  }
  std::string s;
  for (std::size_t i = static_cast<std::size_t>(seen[u]); i < path.size(); ++i)
    s += (s.empty() ? "" : ", ") + path[i];
  return s;
}

}  // namespace

Master::Master(std::vector<Unit*> units, const Wiring& wiring) {
  const Index index(units);
  const std::size_t n = units.size();
  std::vector<std::vector<const Connection*>> connected(n);
  for (std::size_t u = 0; u < n; ++u) connected[u].assign(units[u]->inputs().size(), nullptr);
  std::vector<std::vector<std::pair<std::size_t, std::string>>> next(n);  // feedthrough edges
  std::vector<int> indegree(n, 0);
  for (const Connection& c : wiring) {
    const PortName f = split(c.from, "output"), t = split(c.to, "input");
    const Unit::Output& out = index.output(f, "'" + c.from + "'");
    const auto [u_to, i_in] = index.input(t, "'" + c.to + "'");
    const Unit::Input& in = units[u_to]->inputs()[i_in];
    if (const Connection* prev = connected[u_to][i_in])
      throw WiringError("wiring: input '" + c.to + "' is connected twice (from '" + prev->from +
                        "' and '" + c.from + "')");
    connected[u_to][i_in] = &c;
    const std::size_t u_from = index.unit(f.unit, c.from);
    check_ends(c, *units[u_from], out, *units[u_to], in);
    in.bind(in.slot, out.value);
    if (in.feedthrough) {
      next[u_from].emplace_back(u_to, c.from + " -> " + c.to);
      ++indegree[u_to];
    }
  }
  for (std::size_t u = 0; u < n; ++u)
    for (std::size_t i = 0; i < connected[u].size(); ++i)
      if (connected[u][i] == nullptr)
        throw WiringError("wiring: input '" + units[u]->name() + "." + units[u]->inputs()[i].name +
                          "' is not connected");
  // Kahn's algorithm, the first free unit in the given order first.
  std::vector<bool> done(n, false);
  for (std::size_t placed = 0; placed < n; ++placed) {
    std::size_t u = 0;
    while (u < n && (done[u] || indegree[u] > 0)) ++u;
    if (u == n)
      throw WiringError("wiring: an algebraic loop over feedthrough inputs: " +
                        cycle_text(next, indegree));
    done[u] = true;
    order_.push_back(units[u]);
    for (const auto& edge : next[u]) --indegree[edge.first];
  }
  if (n > 0) period_ = units.front()->period();
  for (const Unit* u : units)
    if (!(u->period() > 0) || std::abs(u->period() - period_) > 1e-12 * period_)
      throw WiringError("wiring: unit '" + u->name() + "' runs at " + fmt_period(u->period()) +
                        ", unit '" + units.front()->name() + "' at " + fmt_period(period_) +
                        " (one grid per run, h > 0)");
}

RunEnd Master::run(long long n, const std::atomic<int>* interrupt,
                   std::atomic<long long>* samples_done) {
  if (broken_) throw std::logic_error("master: a unit threw at sample " + std::to_string(k_) +
                                      "; the run cannot go on");
  if (stopped_) throw std::logic_error("master: the run was stopped at sample " +
                                       std::to_string(k_) + "; it cannot go on");
  RunEnd end;
  end.k = k_;
  if (n < next_) return end;  // computed already
  broken_ = true;  // until the units' calls below return
  if (pending_) {
    for (Unit* u : order_) u->update(next_ - 1);
    pending_ = false;
  }
  for (long long k = next_; k <= n; ++k) {
    if (interrupt != nullptr && k > 0) {
      const int sig = interrupt->load(std::memory_order_relaxed);
      if (sig != 0) {
        end.kind = RunEnd::Kind::kInterrupted;
        end.signal = sig;
        broken_ = false;
        return end;
      }
    }
    if (samples_done != nullptr) samples_done->store(k, std::memory_order_relaxed);
    k_ = k;
    end.k = k;
    for (Unit* u : order_)
      if (u->output(k) == TickResult::kStop && end.by == nullptr) end.by = u;
    next_ = k + 1;
    if (end.by != nullptr) {
      end.kind = RunEnd::Kind::kStopped;
      stopped_ = true;
      break;
    }
    if (k == n) {
      pending_ = true;
      break;
    }
    for (Unit* u : order_) u->update(k);
  }
  broken_ = false;
  return end;
}

MasterState Master::save() {
  if (broken_)
    throw std::logic_error("master: a unit threw at sample " + std::to_string(k_) +
                           "; there is no state to save");
  MasterState s;
  s.next = next_;
  s.pending = pending_;
  s.stopped = stopped_;
  s.units.reserve(order_.size());
  for (Unit* u : order_) s.units.push_back(u->save());
  return s;
}

void Master::restore(const MasterState& s) {
  if (s.units.size() != order_.size())
    throw std::invalid_argument("master: the state holds " + std::to_string(s.units.size()) +
                                " units, the master has " + std::to_string(order_.size()));
  broken_ = true;  // until every unit is restored
  for (std::size_t i = 0; i < order_.size(); ++i) {
    if (!s.units[i])
      throw std::invalid_argument("master: the state of unit '" + order_[i]->name() + "' is empty");
    order_[i]->restore(*s.units[i]);
  }
  next_ = s.next;
  k_ = s.next - 1;
  pending_ = s.pending;
  stopped_ = s.stopped;
  broken_ = false;
}

}  // namespace footfall::scenarios
