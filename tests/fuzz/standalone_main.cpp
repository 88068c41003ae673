// A libFuzzer target run without libFuzzer, for compilers that have none (the default GCC
// build and its test suite). It replays every file it is given (files or folders: the seed
// corpus, the crash regressions), then mutates them at random for --seconds: bit flips,
// interesting bytes and numbers, dictionary tokens, cuts, splices. There is no coverage
// guidance; that is what `tools/fuzz.sh` and clang's libFuzzer are for. A crash, an abort or
// an uncaught exception leaves the input that caused it in crash-<n>.bin (--artifacts).
//
//   fuzz_<target> [--seconds S] [--seed N] [--dict FILE] [--artifacts DIR] <file|dir>...

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

// The input being run, for the signal handler: it must not allocate.
const std::uint8_t* g_current = nullptr;
std::size_t g_current_size = 0;
char g_artifact[4096] = "crash-input.bin";

extern "C" void save_current_input(int signal_number) {
  const int fd = ::open(g_artifact, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    std::size_t written = 0;
    while (written < g_current_size) {
      const ssize_t n = ::write(fd, g_current + written, g_current_size - written);
      if (n <= 0) break;
      written += std::size_t(n);
    }
    ::close(fd);
  }
  const char note[] = "\nfuzz: the input that crashed was saved to ";
  (void)!::write(2, note, sizeof note - 1);
  (void)!::write(2, g_artifact, std::strlen(g_artifact));
  (void)!::write(2, "\n", 1);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

struct Options {
  double seconds = 0;
  std::uint64_t seed = 1;
  fs::path dict;
  fs::path artifacts = ".";
  std::vector<fs::path> inputs;
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "fuzz: " << problem << "\n"
            << "usage: fuzz_<target> [--seconds S] [--seed N] [--dict FILE] [--artifacts DIR] <file|dir>...\n";
  std::exit(2);
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--seconds") o.seconds = std::stod(value());
    else if (a == "--seed") o.seed = std::stoull(value());
    else if (a == "--dict") o.dict = value();
    else if (a == "--artifacts") o.artifacts = value();
    else if (a.starts_with("-")) usage("unknown option " + a);
    else o.inputs.emplace_back(a);
  }
  return o;
}

Bytes read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) usage("cannot read " + file.string());
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Files given, and the files in the folders given (sorted, so runs repeat).
std::vector<fs::path> input_files(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path& p : inputs) {
    if (!fs::exists(p)) usage(p.string() + ": no such file or folder");
    if (!fs::is_directory(p)) { files.push_back(p); continue; }
    std::vector<fs::path> in_dir;
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') in_dir.push_back(e.path());
    std::sort(in_dir.begin(), in_dir.end());
    files.insert(files.end(), in_dir.begin(), in_dir.end());
  }
  return files;
}

void run_one(const Bytes& input) {
  g_current = input.data();
  g_current_size = input.size();
  LLVMFuzzerTestOneInput(input.data(), input.size());
}

}  // namespace

int main(int argc, char** argv) {
  Options options = parse_options(argc, argv);
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  const std::string artifact = (options.artifacts / "crash-input.bin").string();
  if (artifact.size() >= sizeof g_artifact) usage("--artifacts: path too long");
  std::strcpy(g_artifact, artifact.c_str());
  for (int s : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) std::signal(s, save_current_input);

  std::vector<Bytes> corpus;
  for (const fs::path& f : input_files(options.inputs)) corpus.push_back(read_file(f));
  for (const Bytes& input : corpus) run_one(input);
  if (corpus.empty()) corpus.emplace_back();

  pnlidar::fuzz::Mutator mutator(options.seed, options.dict.empty() ? std::vector<std::string>{}
                                                                       : pnlidar::fuzz::read_dictionary(options.dict));
  std::uint64_t executions = corpus.size();
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.seconds);
  while (options.seconds > 0 && std::chrono::steady_clock::now() < end) {
    for (int k = 0; k < 64; ++k, ++executions) run_one(mutator.mutate(corpus));
  }
  std::cout << "fuzz: " << executions << " inputs (" << corpus.size() << " seeds), no crash\n";
  return 0;
}
