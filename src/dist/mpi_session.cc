#include "dist/mpi_session.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include "core/error.h"

#ifdef EVOBALL_HAVE_MPI
#include <mpi.h>
#endif

namespace evoball::dist {

bool StartedByMpiLauncher() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace evoball::dist

#if defined(__SANITIZE_ADDRESS__)
/// In an AddressSanitizer build, libraries stay loaded until exit (return 0, "closed"). OpenMPI
/// unloads its MCA components in MPI_Finalize but keeps what they allocated; LeakSanitizer
/// then sees those allocations in "<unknown module>", which gcc 12's suppressions cannot
/// match (google/sanitizers#89). Kept loaded, they are named, and tools/lsan.supp's OpenMPI
/// lines apply. The linker exports this definition (CMake: --export-dynamic-symbol).
extern "C" int dlclose(void* /*handle*/) { return 0; }
#endif

namespace evoball::dist {

#ifdef EVOBALL_HAVE_MPI

bool BuiltWithMpi() { return true; }

namespace {

void CheckMpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string("MPI ") + what + " failed: " + std::string(text, len));
}

// polls a request until done or the deadline; cancels and throws MpiTimeout on expiry.
void WaitFor(MPI_Request* request, double timeout_s, const std::string& what, MPI_Status* status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int done = 0;
  for (;;) {
    CheckMpi(MPI_Test(request, &done, status), "MPI_Test");
    if (done) return;
    if (std::chrono::steady_clock::now() > deadline) {
      MPI_Cancel(request);
      throw MpiTimeout(what + ": no answer within " + std::to_string(timeout_s) +
                       " s (a rank died or hangs)");
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

}  // namespace

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    CheckMpi(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init");
  }
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

void MpiSession::Send(int to, int tag, const std::string& text, double timeout_s) {
  MPI_Request request;
  CheckMpi(MPI_Issend(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD,
                      &request),
           "MPI_Issend");
  WaitFor(&request, timeout_s, "sending to rank " + std::to_string(to), MPI_STATUS_IGNORE);
}

std::string MpiSession::Receive(int from, int tag, double timeout_s, int* source) {
  // probe for the size first (non-blocking, with the same deadline), then receive.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  MPI_Status status;
  int flag = 0;
  const int peer = from < 0 ? MPI_ANY_SOURCE : from;
  for (;;) {
    CheckMpi(MPI_Iprobe(peer, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag) break;
    if (std::chrono::steady_clock::now() > deadline)
      throw MpiTimeout(
          "waiting for rank " + (from < 0 ? std::string("any") : std::to_string(from)) +
          ": no answer within " + std::to_string(timeout_s) + " s (a rank died or hangs)");
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  CheckMpi(MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
                    MPI_STATUS_IGNORE),
           "MPI_Recv");
  if (source) *source = status.MPI_SOURCE;
  return text;
}

std::string MpiSession::RingExchange(const std::string& to_next, int tag, double timeout_s) {
  if (size_ == 1) return to_next;
  const int next = (rank_ + 1) % size_, prev = (rank_ + size_ - 1) % size_;
  MPI_Request request;
  CheckMpi(MPI_Isend(to_next.data(), static_cast<int>(to_next.size()), MPI_CHAR, next, tag,
                     MPI_COMM_WORLD, &request),
           "MPI_Isend");
  std::string received = Receive(prev, tag, timeout_s);
  WaitFor(&request, timeout_s, "sending to rank " + std::to_string(next), MPI_STATUS_IGNORE);
  return received;
}

std::vector<std::string> MpiSession::Gather(const std::string& mine, int tag, double timeout_s) {
  std::vector<std::string> all;
  if (rank_ != 0) {
    Send(0, tag, mine, timeout_s);
    return all;
  }
  all.resize(static_cast<std::size_t>(size_));
  all[0] = mine;
  for (int r = 1; r < size_; ++r) all[static_cast<std::size_t>(r)] = Receive(r, tag, timeout_s);
  return all;
}

std::string MpiSession::Broadcast(const std::string& from_root, int tag, double timeout_s) {
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) Send(r, tag, from_root, timeout_s);
    return from_root;
  }
  return Receive(0, tag, timeout_s);
}

void MpiSession::Abort(int exit_code) {
  MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::abort();
}

#else

bool BuiltWithMpi() { return false; }

MpiSession::MpiSession() {
  throw InputError("--islands mpi", 0, "",
                   "this evoball was built without MPI: install libopenmpi-dev and "
                   "openmpi-bin, then reconfigure (EVOBALL_WITH_MPI=ON)");
}
MpiSession::~MpiSession() = default;
void MpiSession::Send(int, int, const std::string&, double) {}
std::string MpiSession::Receive(int, int, double, int*) { return {}; }
std::string MpiSession::RingExchange(const std::string& to_next, int, double) { return to_next; }
std::vector<std::string> MpiSession::Gather(const std::string& mine, int, double) { return {mine}; }
std::string MpiSession::Broadcast(const std::string& from_root, int, double) { return from_root; }
void MpiSession::Abort(int) { std::abort(); }

#endif

}  // namespace evoball::dist
