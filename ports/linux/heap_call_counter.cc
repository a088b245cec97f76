// Interposes the heap entry points to count calls. Under AddressSanitizer the sanitizer owns
// malloc, so its documented allocation hooks are used instead of replacing the functions.
#include "ports/linux/heap_call_counter.h"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLIPNET_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define FLIPNET_UNDER_ASAN 1
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<uint64_t> allocations{0};
std::atomic<uint64_t> frees{0};

inline void note_allocation() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
inline void note_free(const volatile void* pointer) {
  if (pointer != nullptr && counting.load(std::memory_order_relaxed))
    frees.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace flipnet::linux_port {

void start_counting_heap_calls() {
  allocations.store(0);
  frees.store(0);
  counting.store(true);
}

HeapCallCount stop_counting_heap_calls() {
  counting.store(false);
  return heap_calls_so_far();
}

HeapCallCount heap_calls_so_far() {
  HeapCallCount count;
  count.allocations = allocations.load();
  count.frees = frees.load();
  return count;
}

}  // namespace flipnet::linux_port

#ifdef FLIPNET_UNDER_ASAN
// Declared here rather than from <sanitizer/allocator_interface.h>, which GCC 12 does not ship;
// both GCC's and clang's ASan runtimes export it.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void on_malloc(const volatile void*, size_t) {
  note_allocation();
}
void on_free(const volatile void* pointer) {
  note_free(pointer);
}
const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace

const char* flipnet::linux_port::heap_call_counter_method() {
  return hooks_installed != 0 ? "sanitizer allocation hooks"
                              : "sanitizer allocation hooks (not installed)";
}
#else
const char* flipnet::linux_port::heap_call_counter_method() {
  return "interposed allocator";
}

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);

// Parameters named as glibc's <stdlib.h> declares them, less its reserved leading underscores.
void* malloc(size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(size_t nmemb, size_t size) {
  note_allocation();
  return __libc_calloc(nmemb, size);
}
void* realloc(void* ptr, size_t size) {
  note_allocation();
  return __libc_realloc(ptr, size);
}
void* memalign(size_t alignment, size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** memptr, size_t alignment, size_t size) {
  note_allocation();
  *memptr = __libc_memalign(alignment, size);
  return *memptr ? 0 : 12;  // ENOMEM
}
void free(void* ptr) {
  note_free(ptr);
  __libc_free(ptr);
}
}

// operator new goes through malloc in libstdc++, but count it directly too in case it does not.
void* operator new(size_t size) {
  void* p = malloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
void* operator new[](size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  free(p);
}
void operator delete[](void* p) noexcept {
  free(p);
}
void operator delete(void* p, size_t /*size*/) noexcept {
  free(p);
}
void operator delete[](void* p, size_t /*size*/) noexcept {
  free(p);
}
#endif
