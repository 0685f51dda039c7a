// libzmq, loaded when the first Groot2 monitor starts (deferred.hpp says why). Each function has
// the signature of its declaration in <zmq.h> and forwards to the real one. The list covers the C
// calls cppzmq makes for contexts, sockets, options, messages, polling and errors; a call that is
// not here fails the link, naming it.
#include <zmq.h>

#include "deferred.hpp"

namespace {

void* zmq() {
  // SONAME of Debian 12's libzmq5.
  static void* handle =
      airet::deferred::open_library("libzmq.so.5", "The Groot2 monitor", "libzmq5");
  return handle;
}

}  // namespace

// One forwarding definition: RET NAME(PARAMS) { return real ARGS; }
#define AIRET_ZMQ(ret, name, params, args)                                       \
  ret name params {                                                              \
    static auto* real = airet::deferred::symbol<decltype(::name)>(zmq(), #name); \
    return real args;                                                            \
  }

extern "C" {

AIRET_ZMQ(int, zmq_errno, (void), ())
AIRET_ZMQ(const char*, zmq_strerror, (int e), (e))
AIRET_ZMQ(void, zmq_version, (int* major, int* minor, int* patch), (major, minor, patch))
AIRET_ZMQ(int, zmq_has, (const char* capability), (capability))
AIRET_ZMQ(void*, zmq_ctx_new, (void), ())
AIRET_ZMQ(int, zmq_ctx_term, (void* c), (c))
AIRET_ZMQ(int, zmq_ctx_shutdown, (void* c), (c))
AIRET_ZMQ(int, zmq_ctx_set, (void* c, int option, int value), (c, option, value))
AIRET_ZMQ(int, zmq_ctx_get, (void* c, int option), (c, option))
AIRET_ZMQ(int, zmq_msg_init, (zmq_msg_t * m), (m))
AIRET_ZMQ(int, zmq_msg_init_size, (zmq_msg_t * m, size_t size), (m, size))
AIRET_ZMQ(int, zmq_msg_init_data,
          (zmq_msg_t * m, void* data, size_t size, zmq_free_fn* ffn, void* hint),
          (m, data, size, ffn, hint))
AIRET_ZMQ(int, zmq_msg_send, (zmq_msg_t * m, void* s, int flags), (m, s, flags))
AIRET_ZMQ(int, zmq_msg_recv, (zmq_msg_t * m, void* s, int flags), (m, s, flags))
AIRET_ZMQ(int, zmq_msg_close, (zmq_msg_t * m), (m))
AIRET_ZMQ(int, zmq_msg_move, (zmq_msg_t * dest, zmq_msg_t* src), (dest, src))
AIRET_ZMQ(int, zmq_msg_copy, (zmq_msg_t * dest, zmq_msg_t* src), (dest, src))
AIRET_ZMQ(void*, zmq_msg_data, (zmq_msg_t * m), (m))
AIRET_ZMQ(size_t, zmq_msg_size, (const zmq_msg_t* m), (m))
AIRET_ZMQ(int, zmq_msg_more, (const zmq_msg_t* m), (m))
AIRET_ZMQ(int, zmq_msg_get, (const zmq_msg_t* m, int property), (m, property))
AIRET_ZMQ(int, zmq_msg_set, (zmq_msg_t * m, int property, int value), (m, property, value))
AIRET_ZMQ(void*, zmq_socket, (void* c, int type), (c, type))
AIRET_ZMQ(int, zmq_close, (void* s), (s))
AIRET_ZMQ(int, zmq_setsockopt, (void* s, int option, const void* value, size_t size),
          (s, option, value, size))
AIRET_ZMQ(int, zmq_getsockopt, (void* s, int option, void* value, size_t* size),
          (s, option, value, size))
AIRET_ZMQ(int, zmq_bind, (void* s, const char* address), (s, address))
AIRET_ZMQ(int, zmq_connect, (void* s, const char* address), (s, address))
AIRET_ZMQ(int, zmq_unbind, (void* s, const char* address), (s, address))
AIRET_ZMQ(int, zmq_disconnect, (void* s, const char* address), (s, address))
AIRET_ZMQ(int, zmq_send, (void* s, const void* buffer, size_t size, int flags),
          (s, buffer, size, flags))
AIRET_ZMQ(int, zmq_send_const, (void* s, const void* buffer, size_t size, int flags),
          (s, buffer, size, flags))
AIRET_ZMQ(int, zmq_recv, (void* s, void* buffer, size_t size, int flags), (s, buffer, size, flags))
AIRET_ZMQ(int, zmq_socket_monitor, (void* s, const char* address, int events), (s, address, events))
AIRET_ZMQ(int, zmq_poll, (zmq_pollitem_t * items, int count, long timeout), (items, count, timeout))
AIRET_ZMQ(int, zmq_proxy, (void* frontend, void* backend, void* capture),
          (frontend, backend, capture))

}  // extern "C"
