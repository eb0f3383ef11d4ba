#include "kicker/agents/planning/planning_tree.h"

#include <algorithm>
#include <array>
#include <limits>
#include <mutex>
#include <numeric>
#include <utility>

namespace kicker {

PlanningTree::PlanningTree(const PlanningModel& model, const MdpModel& mdp, const PlannerConfig& config,
                           std::vector<double> utilities)
    : config_(config), model_(model), mdp_(mdp), fallback_(mdp),
      leaf_(config_, model.sim.table.field.length, std::move(utilities)),
      counts_(static_cast<int>(config.reactions.size()), config.prior_count) {
  for (int i = 0; i < config_.threads; ++i) workers_.push_back(std::make_unique<PlayoutWorker>(model_, mdp_, config_));
  if (config_.threads > 1) pool_ = std::make_unique<ThreadPool>(config_.threads);
}

PlanningTree::~PlanningTree() {
  if (running_.valid()) running_.wait();
}

std::optional<MdpAction> PlanningTree::poll(MdpState state, const ActionMask& mask) {
  if (!running_.valid()) {
    running_mask_ = OwnedMask(mask);
    std::optional<DecisionContext> context = std::exchange(context_, std::nullopt);
    running_ = std::async(std::launch::async,
                          [this, state, context] { return plan(state, running_mask_.view(), context); });
  }
  if (running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    context_.reset();  // the plan runs from the context it started with
    return std::nullopt;
  }
  const MdpAction a = running_.get();
  for (const Transition& t : std::exchange(deferred_, {})) observe(t);
  return a;
}

bool PlanningTree::past_deadline() const {
  if (config_.deadline <= 0) return false;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >= config_.deadline;
}

// the decision tree's choice first, then the others by action id
std::vector<MdpAction> PlanningTree::candidates(MdpState state, const ActionMask& mask, int layer) {
  std::vector<MdpAction> out;
  const MdpAction first = fallback_.choose(state, mask);
  if (mask.test(first)) out.push_back(first);
  for (MdpAction a : mdp_.actions(state))
    if (mask.test(a) && a != first) out.push_back(a);
  const std::size_t keep = static_cast<std::size_t>(config_.actions_per_layer[static_cast<std::size_t>(layer)]);
  if (out.size() > keep) out.resize(keep);
  return out;
}

// the most probable reactions in the state's situation
std::vector<int> PlanningTree::reactions_for(MdpState state, int layer) const {
  const int s = ReactionCounts::situation(state);
  std::vector<int> h(static_cast<std::size_t>(counts_.hypotheses()));
  std::iota(h.begin(), h.end(), 0);
  std::stable_sort(h.begin(), h.end(), [&](int a, int b) { return counts_.probability(s, a) > counts_.probability(s, b); });
  const std::size_t keep = static_cast<std::size_t>(config_.reactions_per_layer[static_cast<std::size_t>(layer)]);
  if (h.size() > keep) h.resize(keep);
  return h;
}

bool PlanningTree::expand(const std::vector<int>& frontier) {
  // every (node, action, reaction) of the layer is one job
  struct Job {
    int node;
    std::size_t edge;
  };
  std::vector<Job> jobs;
  for (int n : frontier) {
    Node& node = tree_[static_cast<std::size_t>(n)];
    const std::vector<int> reactions = reactions_for(node.start.state, node.layer);
    const int s = ReactionCounts::situation(node.start.state);
    double mass = 0;
    for (int h : reactions) mass += counts_.probability(s, h);
    const int samples = config_.samples_per_layer[static_cast<std::size_t>(node.layer)];
    for (MdpAction a : candidates(node.start.state, node.mask.view(), node.layer))
      for (int h : reactions)
        for (int k = 0; k < samples; ++k) {
          node.edges.push_back(Edge{a, h, k, counts_.probability(s, h) / mass / samples, PlayoutResult{}, -1});
          jobs.push_back(Job{n, node.edges.size() - 1});
        }
  }
  std::vector<char> done(jobs.size(), 0);
  auto run = [&](int j, PlayoutWorker& w) {
    if (past_deadline()) return;
    const Job& job = jobs[static_cast<std::size_t>(j)];
    Node& node = tree_[static_cast<std::size_t>(job.node)];
    Edge& e = node.edges[job.edge];
    // one seed per (node, reaction, sample): every action meets the same
    // reactions, and the playouts share their watch and settle cycles
    const std::uint64_t key = (static_cast<std::uint64_t>(job.node) * kMaxPlanningSamples +
                               static_cast<std::uint64_t>(e.sample)) * kMaxPlanningReactions +
                              static_cast<std::uint64_t>(e.reaction);
    e.result = w.play(node.start, e.action, e.reaction, derive_seed(config_.seed, key), key);
    done[static_cast<std::size_t>(j)] = 1;
  };
  const std::int64_t cycles_before = [&] {
    std::int64_t c = 0;
    for (auto& w : workers_) c += w->cycles();
    return c;
  }();
  if (!pool_) {
    for (std::size_t j = 0; j < jobs.size(); ++j) run(static_cast<int>(j), *workers_[0]);
  } else {
    std::mutex mutex;
    std::vector<PlayoutWorker*> free;
    for (auto& w : workers_) free.push_back(w.get());
    pool_->run(static_cast<int>(jobs.size()), [&](int j) {
      PlayoutWorker* w;
      {
        std::lock_guard<std::mutex> lock(mutex);
        w = free.back();
        free.pop_back();
      }
      run(j, *w);
      std::lock_guard<std::mutex> lock(mutex);
      free.push_back(w);
    });
  }
  for (auto& w : workers_) stats_.cycles += w->cycles();
  stats_.cycles -= cycles_before;
  const std::int64_t finished = std::count(done.begin(), done.end(), 1);
  stats_.playouts += finished;
  stats_.last_playouts += finished;
  if (finished < static_cast<std::int64_t>(jobs.size())) {
    // the deadline cut the layer: its nodes stay leaves
    for (int n : frontier) tree_[static_cast<std::size_t>(n)].edges.clear();
    return false;
  }
  for (int n : frontier) {
    Node& node = tree_[static_cast<std::size_t>(n)];
    node.expanded = true;
    ++stats_.nodes;
    ++stats_.last_nodes;
    for (Edge& e : node.edges) {
      if (!e.result.played) ++stats_.unplayed;
      if (!e.result.next) continue;
      Node child;
      child.start = *e.result.next;
      child.mask = e.result.next_mask;
      child.layer = node.layer + 1;
      child.leaf = leaf_.of_state(child.start.state, e.result.ball_x, e.result.controller);
      e.result.next.reset();  // the child holds the state now
      e.child = static_cast<int>(tree_.size());
      tree_.push_back(std::move(child));
    }
  }
  return true;
}

double PlanningTree::q(const Edge& e) const {
  if (e.child >= 0 && tree_[static_cast<std::size_t>(e.child)].expanded)
    return config_.step_reward + config_.gamma * value(e.child);
  if (e.child >= 0) return tree_[static_cast<std::size_t>(e.child)].leaf;
  return leaf_(e.result);
}

double PlanningTree::value(int n) const {
  const Node& node = tree_[static_cast<std::size_t>(n)];
  if (!node.expanded) return node.leaf;
  // max over actions of the reaction-weighted mean
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < node.edges.size();) {
    const MdpAction a = node.edges[i].action;
    double v = 0;
    for (; i < node.edges.size() && node.edges[i].action == a; ++i) v += node.edges[i].p * q(node.edges[i]);
    best = std::max(best, v);
  }
  return best;
}

MdpAction PlanningTree::choose(MdpState state, const ActionMask& mask) {
  return plan(state, mask, std::exchange(context_, std::nullopt));
}

MdpAction PlanningTree::plan(MdpState state, const ActionMask& mask, std::optional<DecisionContext> context) {
  ++stats_.decisions;
  pending_.reset();
  if (mask.count() <= 1 || !context) return fallback_.choose(state, mask);
  started_ = std::chrono::steady_clock::now();
  stats_.last_playouts = stats_.last_nodes = 0;
  stats_.last_depth = 0;
  std::optional<PlanningNode> root = workers_[0]->root(*context, state);
  if (!root) return fallback_.choose(state, mask);
  tree_.clear();
  for (auto& w : workers_) w->forget();
  tree_.push_back(Node{std::move(*root), OwnedMask(mask), 0, 0.0, false, {}});

  // layer by layer, to the depth or the deadline
  std::vector<int> frontier{0};
  for (int layer = 0; layer < config_.depth && !frontier.empty(); ++layer) {
    if (layer > 0 && past_deadline()) break;
    if (!expand(frontier)) break;
    stats_.last_depth = layer + 1;
    std::vector<int> next;
    for (int n : frontier)
      for (const Edge& e : tree_[static_cast<std::size_t>(n)].edges)
        if (e.child >= 0) next.push_back(e.child);
    frontier = std::move(next);
  }
  stats_.last_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const Node& r = tree_[0];
  if (!r.expanded) return fallback_.choose(state, mask);
  ++stats_.planned;

  // the root's best action; ties go to the earlier candidate (the decision tree's)
  last_values_.clear();
  std::optional<MdpAction> best;
  double best_value = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.edges.size();) {
    const MdpAction a = r.edges[i].action;
    double v = 0;
    for (; i < r.edges.size() && r.edges[i].action == a; ++i) v += r.edges[i].p * q(r.edges[i]);
    last_values_.push_back({a, v});
    if (v > best_value) {
      best_value = v;
      best = a;
    }
  }
  // what each reaction predicted for the chosen action (the most frequent
  // end of its playouts; none where one did not play it), to count once it ended
  constexpr int kOutcomes = static_cast<int>(Outcome::Undecided) + 1;
  std::vector<std::array<int, kOutcomes>> ends(static_cast<std::size_t>(counts_.hypotheses()), std::array<int, kOutcomes>{});
  std::vector<std::array<double, kOutcomes>> seconds(ends.size(), std::array<double, kOutcomes>{});
  std::vector<char> unplayed(ends.size(), 0);
  for (const Edge& e : r.edges) {
    if (e.action != *best) continue;
    const auto h = static_cast<std::size_t>(e.reaction);
    const auto o = static_cast<std::size_t>(e.result.outcome);
    if (!e.result.played) unplayed[h] = 1;
    ++ends[h][o];
    seconds[h][o] = std::max(seconds[h][o], e.result.seconds);
  }
  Pending p{state, *best, std::vector<std::optional<Prediction>>(ends.size())};
  for (std::size_t h = 0; h < ends.size(); ++h) {
    if (unplayed[h]) continue;
    int most = 0;
    for (int o = 0; o < kOutcomes; ++o)
      if (ends[h][static_cast<std::size_t>(o)] > most) {
        most = ends[h][static_cast<std::size_t>(o)];
        p.predicted[h] = Prediction{static_cast<Outcome>(o), seconds[h][static_cast<std::size_t>(o)]};
      }
  }
  pending_ = std::move(p);
  return *best;
}

void PlanningTree::observe(const Transition& t) {
  if (running_.valid()) {
    deferred_.push_back(t);
    return;
  }
  if (!pending_ || t.credited || t.state != pending_->state || t.action != pending_->action) return;
  counts_.count(ReactionCounts::situation(t.state), pending_->predicted, outcome_of(t.next), t.duration);
  pending_.reset();
}

}  // namespace kicker
