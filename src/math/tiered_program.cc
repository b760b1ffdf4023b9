#include "math/tiered_program.h"

#include <atomic>
#include <bit>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "math/program_compiler.h"

namespace ppcbed {

using Mode = CompileSettings::Mode;

// kQueued: the cache is being searched, or the program compiled, in the background.
enum class Tier { kInterpreting, kQueued, kUnverified, kCompiled, kGaveUp };

struct TieredProgram::Entry {
  std::string source;
  std::vector<std::string> flags;
  CompileSettings settings;  // as they were when the entry was made
  std::atomic<Tier> tier{Tier::kInterpreting};
  std::atomic<bool> searched{false};  // the cache was searched and held no object
  std::atomic<long long> work{0};     // operations interpreted so far, in this process
  std::mutex work_mutex;              // held while searching or compiling
  std::mutex state_mutex;             // guards why and verification
  std::condition_variable settled;    // notified when tier leaves kQueued
  ProgramFunction function = nullptr;
  std::string why;  // why it is not compiled (kGaveUp), or where the object is
};

namespace {

// Programs from this size on are compiled for size where AVX2 is missing: the n = 4 recursion
// is fetched again after every mj_step has evicted it (docs/benchmarks.md).
constexpr int kCompileForSizeFrom = 1000;

bool HasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

// -fno-math-errno: the program never reads errno (sqrt becomes one instruction, correctly
// rounded either way); -ffp-contract=off and -fno-fast-math keep every operation as written.
// -mavx2 gives the same IEEE operations in smaller code; it is part of the cache key.
std::vector<std::string> Flags(int operations) {
  std::vector<std::string> flags = {"-x", "c"};
  if (HasAvx2()) {
    flags.insert(flags.end(), {"-O2", "-mavx2"});
  } else {
    flags.push_back(operations >= kCompileForSizeFrom ? "-Os" : "-O2");
  }
  flags.insert(flags.end(), {"-ffp-contract=off", "-fno-fast-math", "-fno-math-errno", "-fPIC", "-shared"});
  return flags;
}

// Bitwise equality, any NaN equal to any NaN (their payloads are not the arithmetic's).
bool SameBits(const double* a, const double* b, int n) {
  for (int k = 0; k < n; ++k) {
    if (std::isnan(a[k]) && std::isnan(b[k])) continue;
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  }
  return true;
}

// Searches the cache for, or compiles, e's object, and publishes what came of it.
void Settle(TieredProgram::Entry& e, bool compile, const std::atomic<bool>* cancel) {
  std::lock_guard<std::mutex> work(e.work_mutex);
  const Tier now = e.tier.load();
  if (now != Tier::kInterpreting && now != Tier::kQueued) return;  // settled meanwhile
  const LoadedProgram loaded = FindOrCompile(e.source, e.flags, e.settings, compile, cancel);
  std::lock_guard<std::mutex> state(e.state_mutex);
  e.function = loaded.function;
  Tier next = Tier::kInterpreting;
  if (loaded.function != nullptr) {
    e.why = loaded.where;
    next = Tier::kUnverified;
  } else if (!loaded.problem.empty()) {
    e.why = "compiling failed: " + loaded.problem;
    next = Tier::kGaveUp;
  } else {
    e.searched = true;
  }
  e.tier.store(next, std::memory_order_release);
  e.settled.notify_all();
}

// One thread that searches and compiles for every entry, so that the loops go on interpreting
// meanwhile. At exit it finishes the work under way, for at most kExitGrace (a short run's
// compile then still fills the cache for the next), and kills what is left.
class BackgroundCompiler {
 public:
  static constexpr std::chrono::seconds kExitGrace{10};

  static BackgroundCompiler& Instance() {
    static BackgroundCompiler worker;
    return worker;
  }
  void Submit(std::shared_ptr<TieredProgram::Entry> entry, bool compile) {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back({std::move(entry), compile});
    if (!thread_.joinable()) thread_ = std::thread([this] { Loop(); });
    wake_.notify_all();
  }
  ~BackgroundCompiler() {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      idle_.wait_for(lock, kExitGrace, [this] { return jobs_.empty() && !busy_; });
      cancel_ = true;
      wake_.notify_all();
    }
    if (thread_.joinable()) thread_.join();
  }

 private:
  struct Job {
    std::shared_ptr<TieredProgram::Entry> entry;
    bool compile;
  };
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return cancel_ || !jobs_.empty(); });
      if (cancel_) return;
      Job job = std::move(jobs_.front());
      jobs_.pop_front();
      busy_ = true;
      lock.unlock();
      Settle(*job.entry, job.compile, &cancel_);
      lock.lock();
      busy_ = false;
      idle_.notify_all();
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Job> jobs_;
  bool busy_ = false;
  std::atomic<bool> cancel_{false};
  std::thread thread_;
};

void Queue(const std::shared_ptr<TieredProgram::Entry>& e, bool compile) {
  Tier expected = Tier::kInterpreting;
  if (e->tier.compare_exchange_strong(expected, Tier::kQueued)) BackgroundCompiler::Instance().Submit(e, compile);
}

std::shared_ptr<TieredProgram::Entry> EntryFor(const std::string& source, int operations) {
  static std::mutex mutex;
  static std::unordered_map<std::string, std::shared_ptr<TieredProgram::Entry>> entries;
  const CompileSettings settings = CurrentCompileSettings();
  const std::vector<std::string> flags = Flags(operations);
  std::string identity = ModeName(settings.mode) + "\n" + settings.cache_folder.string() + "\n";
  for (const std::string& word : CompilerWords(settings)) identity += word + " ";
  std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<TieredProgram::Entry>& e = entries[identity + "\n" + source];
  if (e) return e;
  e = std::make_shared<TieredProgram::Entry>();
  e->source = source;
  e->flags = flags;
  e->settings = settings;
  if (settings.mode == Mode::kWhenItPays) Queue(e, false);  // an object an earlier process compiled
  return e;
}

}  // namespace

TieredProgram::TieredProgram(StraightLineProgram program)
    : program_(std::make_shared<const StraightLineProgram>(std::move(program))),
      entry_(EntryFor(program_->CSource(kProgramFunctionName), program_->operations())) {}

bool TieredProgram::CompileNow() const {
  AwaitBackgroundWork();
  Settle(*entry_, true, nullptr);
  const Tier tier = entry_->tier.load();
  return tier == Tier::kUnverified || tier == Tier::kCompiled;
}

void TieredProgram::AwaitBackgroundWork() const {
  std::unique_lock<std::mutex> lock(entry_->state_mutex);
  entry_->settled.wait(lock, [&] { return entry_->tier.load() != Tier::kQueued; });
}

void TieredProgram::Run(const double* inputs, double* outputs) const {
  if (RunCompiled(inputs, outputs)) return;
  thread_local std::vector<double> scratch;
  program_->Run(inputs, outputs, &scratch);
}

bool TieredProgram::RunCompiled(const double* inputs, double* outputs) const {
  Entry& e = *entry_;
  const Tier tier = e.tier.load(std::memory_order_acquire);
  if (tier == Tier::kCompiled) {
    e.function(inputs, outputs);
    return true;
  }
  if (tier == Tier::kUnverified) {
    Verify(inputs, outputs);
    return true;
  }
  if ((tier == Tier::kInterpreting || tier == Tier::kQueued) && e.settings.mode != Mode::kOff) Account();
  return false;
}

// Once: the compiled object against the interpreter; outputs are the interpreter's.
void TieredProgram::Verify(const double* inputs, double* outputs) const {
  thread_local std::vector<double> scratch;
  program_->Run(inputs, outputs, &scratch);
  Entry& e = *entry_;
  std::lock_guard<std::mutex> lock(e.state_mutex);
  if (e.tier != Tier::kUnverified) return;
  std::vector<double> compiled(static_cast<size_t>(program_->outputs()));
  e.function(inputs, compiled.data());
  const bool same = SameBits(outputs, compiled.data(), program_->outputs());
  if (!same) e.why = "the compiled object " + e.why + " disagrees with the interpreter (a fast-math compiler?)";
  e.tier.store(same ? Tier::kCompiled : Tier::kGaveUp, std::memory_order_release);
}

// Counts one interpreted run. Mode now compiles at the first, waiting for the compiler; auto
// queues the compile once the interpreted work has reached kCompileWork and the cache has
// been searched in vain.
void TieredProgram::Account() const {
  Entry& e = *entry_;
  const long long done = e.work.fetch_add(program_->operations(), std::memory_order_relaxed);
  if (e.settings.mode == Mode::kNow) {
    std::unique_lock<std::mutex> lock(e.work_mutex, std::try_to_lock);  // the others interpret meanwhile
    if (!lock || e.tier != Tier::kInterpreting) return;
    lock.unlock();
    Settle(e, true, nullptr);
    return;
  }
  if (done + program_->operations() >= kCompileWork && e.searched.load()) Queue(entry_, true);
}

std::string TieredProgram::runner() const {
  std::lock_guard<std::mutex> lock(entry_->state_mutex);
  switch (entry_->tier.load()) {
    case Tier::kCompiled: return "compiled (" + entry_->why + ")";
    case Tier::kUnverified: return "compiled, not yet checked against the interpreter (" + entry_->why + ")";
    case Tier::kGaveUp: return "interpreted: " + entry_->why;
    case Tier::kQueued: return "interpreted (compiling in the background)";
    case Tier::kInterpreting: break;
  }
  return entry_->settings.mode == Mode::kOff ? "interpreted (compiling is off)" : "interpreted (not yet worth compiling)";
}

}  // namespace ppcbed
