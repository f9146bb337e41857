// An LD_PRELOAD shim that makes the n-th file-writing call of a process fail, as a full or failing disk would, so
// that tests/test_fault_injection.cc can check every writer of the project against it: the old file intact, no
// partial file under the final name, a non-zero exit with a clear message.
//
//   SAFEGYM_FAULT_AT=n          the n-th counted call (from 1) fails; unset or 0: none fails
//   SAFEGYM_FAULT_ERRNO=name    ENOSPC (default) or EIO: the errno the failing call sets
//   SAFEGYM_FAULT_LOG=path      append one line per counted call ("3 rename") to `path`, to learn how many there are
//
// Counted calls: creating a file (open/openat with O_CREAT), write/pwrite to a regular file opened for writing,
// fsync/fdatasync (files and folders), close of a regular file opened for writing, rename/renameat, and stdio's
// fwrite/fputs/fflush/fclose on such a file (glibc's stdio writes through internal calls no shim can see).
// Standard input, output and error are never counted: the messages under test go there.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

static atomic_long calls_so_far;

static long fault_at(void) {
  const char* text = getenv("SAFEGYM_FAULT_AT");
  return text ? atol(text) : 0;
}

static int fault_errno(void) {
  const char* text = getenv("SAFEGYM_FAULT_ERRNO");
  return text && strcmp(text, "EIO") == 0 ? EIO : ENOSPC;
}

// Log through raw system calls: the shim's own writes must not be counted, nor go through stdio.
static void log_call(long number, const char* kind) {
  const char* path = getenv("SAFEGYM_FAULT_LOG");
  if (!path) return;
  char line[64];
  const int length = snprintf(line, sizeof line, "%ld %s\n", number, kind);
  const long fd = syscall(SYS_openat, AT_FDCWD, path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  syscall(SYS_write, fd, line, (size_t)length);
  syscall(SYS_close, fd);
}

// Count one call; true if it is the one that must fail (errno is then set).
static int counted_call_fails(const char* kind) {
  const long number = atomic_fetch_add(&calls_so_far, 1) + 1;
  log_call(number, kind);
  if (number != fault_at()) return 0;
  errno = fault_errno();
  return 1;
}

static int is_written_file(int fd) {
  if (fd <= 2) return 0;
  struct stat status;
  if (fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) return 0;
  const int flags = fcntl(fd, F_GETFL);
  return flags >= 0 && (flags & O_ACCMODE) != O_RDONLY;
}

static int is_synced_file(int fd) {
  if (fd <= 2) return 0;
  struct stat status;
  return fstat(fd, &status) == 0 && (S_ISREG(status.st_mode) || S_ISDIR(status.st_mode));
}

static int is_written_stream(FILE* stream) { return stream && is_written_file(fileno(stream)); }

// The next definition of `name` (libc's, or a sanitizer's interceptor), looked up once.
#define REAL(name)                                                                     \
  ({                                                                                   \
    static __typeof__(&name) real_;                                                    \
    if (!real_) real_ = (__typeof__(&name))dlsym(RTLD_NEXT, #name);                    \
    real_;                                                                             \
  })

static int mode_argument(int flags, va_list arguments) {
  return (flags & O_CREAT) || (flags & O_TMPFILE) == O_TMPFILE ? va_arg(arguments, int) : 0;
}

int open(const char* path, int flags, ...) {
  va_list arguments;
  va_start(arguments, flags);
  const int mode = mode_argument(flags, arguments);
  va_end(arguments);
  if ((flags & O_CREAT) && counted_call_fails("open")) return -1;
  return REAL(open)(path, flags, mode);
}

int open64(const char* path, int flags, ...) {
  va_list arguments;
  va_start(arguments, flags);
  const int mode = mode_argument(flags, arguments);
  va_end(arguments);
  if ((flags & O_CREAT) && counted_call_fails("open")) return -1;
  return REAL(open64)(path, flags, mode);
}

int openat(int directory, const char* path, int flags, ...) {
  va_list arguments;
  va_start(arguments, flags);
  const int mode = mode_argument(flags, arguments);
  va_end(arguments);
  if ((flags & O_CREAT) && counted_call_fails("open")) return -1;
  return REAL(openat)(directory, path, flags, mode);
}

ssize_t write(int fd, const void* data, size_t size) {
  if (is_written_file(fd) && counted_call_fails("write")) return -1;
  return REAL(write)(fd, data, size);
}

ssize_t pwrite(int fd, const void* data, size_t size, off_t offset) {
  if (is_written_file(fd) && counted_call_fails("write")) return -1;
  return REAL(pwrite)(fd, data, size, offset);
}

int fsync(int fd) {
  if (is_synced_file(fd) && counted_call_fails("fsync")) return -1;
  return REAL(fsync)(fd);
}

int fdatasync(int fd) {
  if (is_synced_file(fd) && counted_call_fails("fsync")) return -1;
  return REAL(fdatasync)(fd);
}

// A failing close still releases the descriptor, as the kernel's does.
int close(int fd) {
  const int fails = is_written_file(fd) && counted_call_fails("close");
  const int result = REAL(close)(fd);
  if (!fails) return result;
  errno = fault_errno();
  return -1;
}

int rename(const char* from, const char* to) {
  if (counted_call_fails("rename")) return -1;
  return REAL(rename)(from, to);
}

int renameat(int from_directory, const char* from, int to_directory, const char* to) {
  if (counted_call_fails("rename")) return -1;
  return REAL(renameat)(from_directory, from, to_directory, to);
}

size_t fwrite(const void* data, size_t size, size_t count, FILE* stream) {
  if (is_written_stream(stream) && counted_call_fails("fwrite")) return 0;
  return REAL(fwrite)(data, size, count, stream);
}

int fputs(const char* text, FILE* stream) {
  if (is_written_stream(stream) && counted_call_fails("fwrite")) return EOF;
  return REAL(fputs)(text, stream);
}

int fflush(FILE* stream) {
  if (is_written_stream(stream) && counted_call_fails("fflush")) return EOF;
  return REAL(fflush)(stream);
}

int fclose(FILE* stream) {
  const int fails = is_written_stream(stream) && counted_call_fails("fclose");
  const int result = REAL(fclose)(stream);
  if (!fails) return result;
  errno = fault_errno();
  return EOF;
}
