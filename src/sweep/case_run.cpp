#include "takt/sweep/case_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/sweep/sweep_command.hpp"

namespace takt {
namespace {

constexpr std::string_view kDoneFile = "done.json";
constexpr std::string_view kLogFile = "log.txt";  // the command's standard error: kept, not an output
constexpr int kExecFailedStatus = 127;
constexpr auto kFirstPoll = std::chrono::microseconds(200);
constexpr auto kLongestPoll = std::chrono::milliseconds(10);

// The child's side of the fork: only async-signal-safe calls, on what the parent prepared.
[[noreturn]] void exec_child(const std::vector<char*>& argv, const char* cwd, const char* out_path,
                             const char* err_path, pid_t parent) {
  (void)prctl(PR_SET_PDEATHSIG, SIGKILL);             // a sweep killed takes its running cases with it
  if (getppid() != parent) _exit(kExecFailedStatus);  // killed before the line above took effect
  (void)setpgid(0, 0);
  const int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = open(err_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0 || dup2(out, STDOUT_FILENO) < 0 || dup2(err, STDERR_FILENO) < 0 || chdir(cwd) != 0)
    _exit(kExecFailedStatus);
  execv(argv[0], argv.data());
  _exit(kExecFailedStatus);
}

struct ChildEnd {
  int status = 0;
  bool timed_out = false;
};

ChildEnd run_child(const std::vector<std::string>& words, const CaseRun& run,
                   const std::filesystem::path& out, const std::filesystem::path& err) {
  std::vector<std::string> owned = words;
  std::vector<char*> argv;
  for (std::string& w : owned) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string cwd = run.working_folder.empty() ? "." : run.working_folder.string();
  const std::string out_path = out.string(), err_path = err.string();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start a case: fork failed");
  if (pid == 0) exec_child(argv, cwd.c_str(), out_path.c_str(), err_path.c_str(), parent);
  const auto start = std::chrono::steady_clock::now();
  auto poll = kFirstPoll;
  ChildEnd end;
  while (true) {
    const pid_t done = waitpid(pid, &end.status, WNOHANG);
    if (done == pid) return end;
    if (run.timeout &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > *run.timeout) {
      (void)kill(-pid, SIGKILL);
      (void)kill(pid, SIGKILL);
      (void)waitpid(pid, &end.status, 0);
      end.timed_out = true;
      return end;
    }
    std::this_thread::sleep_for(poll);
    poll = std::min(poll * 2, std::chrono::duration_cast<std::chrono::microseconds>(kLongestPoll));
  }
}

std::string last_line(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_text_file(file);
  } catch (const InputError&) {
    return {};
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::size_t eol = text.rfind('\n');
  std::string line = eol == std::string::npos ? text : text.substr(eol + 1);
  if (line.rfind("error: ", 0) == 0) line.erase(0, 7);
  return line;
}

// The command's outputs: not done.json, not the log, not a file being written (AtomicFile's and the
// printed figures' temporaries are hidden files).
bool is_output(const std::filesystem::path& relative) {
  return relative != kDoneFile && relative != kLogFile && relative.filename().string().front() != '.';
}

// Every output of the case, by its path in the folder, sorted: what done.json holds the digests of.
std::vector<std::filesystem::path> outputs_of(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::filesystem::path relative = std::filesystem::relative(entry.path(), folder);
    if (is_output(relative)) files.push_back(relative);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Clears what an earlier, unfinished run of the case left, keeping the case's file.
void clear_case_folder(const CaseRun& run) {
  for (const auto& entry : std::filesystem::directory_iterator(run.folder)) {
    if (entry.path() != run.file) std::filesystem::remove_all(entry.path());
  }
}

void write_done(const CaseRun& run, const CaseOutcome& outcome) {
  nlohmann::ordered_json done;
  done["status"] = outcome.ok ? "ok" : "failed";
  if (!outcome.ok) done["message"] = outcome.message;
  done["command_line"] = case_command_line(run);
  done["command_line"][0] = "takt";  // the words after the executable's own path, which may move
  nlohmann::ordered_json digests = nlohmann::ordered_json::object();
  for (const std::filesystem::path& f : outputs_of(run.folder))
    digests[f.generic_string()] = sha256_of_file(run.folder / f);
  done["outputs"] = digests;
  write_file_atomically(run.folder / kDoneFile, done.dump(2) + "\n", "--out");
}

// The message with the case's folder left out ("case.toml: wafer…"): the same wherever DIR is.
std::string without_folder(std::string message, const std::filesystem::path& folder) {
  const std::string prefix = folder.string() + "/";
  for (std::size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix, at))
    message.erase(at, prefix.size());
  return message;
}

CaseOutcome outcome_of(const ChildEnd& end, const CaseRun& run, const std::filesystem::path& err) {
  if (end.timed_out) return {false, "stopped after its timeout of " + format_number(*run.timeout) + " s"};
  if (WIFEXITED(end.status) && WEXITSTATUS(end.status) == 0) return {true, {}};
  std::string message = without_folder(last_line(err), run.folder);
  if (WIFSIGNALED(end.status)) message = "killed by signal " + std::to_string(WTERMSIG(end.status));
  if (WIFEXITED(end.status) && WEXITSTATUS(end.status) == kExecFailedStatus && message.empty())
    message = "could not run " + run.executable.string();
  return {false, message.empty() ? "exit status " + std::to_string(WEXITSTATUS(end.status)) : message};
}

}  // namespace

std::vector<std::string> case_command_line(const CaseRun& run) {
  const SweepCommand& command = sweep_command(run.command, "command");
  std::vector<std::string> words{run.executable.string(), run.command, run.file.string()};
  if (!command.prints) words.insert(words.end(), {"--out", run.folder.string()});
  bool threads_set = false;
  for (const SweepArg& a : run.args) {
    threads_set = threads_set || a.name == "threads";
    if (const auto* flag = std::get_if<bool>(&a.value)) {
      if (*flag) words.push_back("--" + a.name);
      continue;
    }
    words.insert(words.end(), {"--" + a.name, value_text(a.value)});
  }
  if (command.threads && !threads_set) words.insert(words.end(), {"--threads", "1"});
  return words;
}

CaseOutcome run_case(const CaseRun& run) {
  const SweepCommand& command = sweep_command(run.command, "command");
  std::filesystem::remove(run.folder / kDoneFile);
  clear_case_folder(run);
  const std::filesystem::path printed = run.folder / (".tmp-" + std::string(command.summary));
  const std::filesystem::path err = run.folder / kLogFile;
  const ChildEnd end = run_child(case_command_line(run), run, command.prints ? printed : "/dev/null", err);
  CaseOutcome outcome = outcome_of(end, run, err);
  if (command.prints) {
    if (outcome.ok) {
      std::filesystem::rename(printed, run.folder / command.summary);
    } else {
      std::filesystem::remove(printed);
    }
  }
  write_done(run, outcome);
  return outcome;
}

std::optional<CaseOutcome> completed_case(const CaseRun& run) {
  const std::filesystem::path done_file = run.folder / kDoneFile;
  if (!std::filesystem::is_regular_file(done_file)) return std::nullopt;
  nlohmann::json done;
  try {
    done = nlohmann::json::parse(read_text_file(done_file));
    std::vector<std::string> words = case_command_line(run);
    words[0] = "takt";
    if (done.at("command_line") != nlohmann::json(words)) return std::nullopt;
    const auto& outputs = done.at("outputs");
    std::vector<std::string> listed;
    for (const auto& [name, digest] : outputs.items()) {
      const std::filesystem::path file = run.folder / name;
      if (!std::filesystem::is_regular_file(file) || sha256_of_file(file) != digest.get<std::string>())
        return std::nullopt;
      listed.push_back(name);
    }
    std::vector<std::string> present;
    for (const std::filesystem::path& f : outputs_of(run.folder)) present.push_back(f.generic_string());
    std::sort(listed.begin(), listed.end());
    if (listed != present) return std::nullopt;
    const bool ok = done.at("status") == "ok";
    return CaseOutcome{ok, ok ? std::string() : done.value("message", std::string())};
  } catch (const std::exception&) {
    return std::nullopt;  // a done.json that does not read back: the case runs again
  }
}

}  // namespace takt
