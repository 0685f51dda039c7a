// libssl (with libcrypto), loaded on the first `--server https://…` or `--server http://…` call of
// the `airet` command line (deferred.hpp says why): the two libraries are BIND_NOW and carry some
// 19,000 relocations, which cost every `airet` start-up about a millisecond. Only `airet` links
// this file (src/app/CMakeLists.txt); airetd, a server, links OpenSSL itself. Each function has
// the signature of its declaration in <openssl/*.h> and forwards to the real one. The list is
// every OpenSSL symbol the service room's client pulls into `airet` (`nm -u`); a new call that is
// not here makes `airet` need libssl again, which tests/app/test_cli.cpp
// (Cli.LinksOnlyWhatEveryRunNeeds) reports.
#include <openssl/bio.h>
#include <openssl/crypto.h>
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

#include "deferred.hpp"

namespace {

void* libssl() {
  // SONAME of Debian 12's libssl3 (OpenSSL 3); it brings libcrypto.so.3, whose symbols dlsym
  // finds through this handle too.
  static void* handle =
      airet::deferred::open_library("libssl.so.3", "--server (the airetd client)", "libssl3");
  return handle;
}

}  // namespace

// One forwarding definition: RET NAME(PARAMS) { return real ARGS; }
#define AIRET_SSL(ret, name, params, args)                                          \
  ret name params {                                                                 \
    static auto* real = airet::deferred::symbol<decltype(::name)>(libssl(), #name); \
    return real args;                                                               \
  }

extern "C" {

// libcrypto: BIO, errors, memory, certificates.
AIRET_SSL(long, BIO_ctrl, (BIO * b, int cmd, long larg, void* parg), (b, cmd, larg, parg))
AIRET_SSL(size_t, BIO_ctrl_pending, (BIO * b), (b))
AIRET_SSL(int, BIO_free, (BIO * a), (a))
AIRET_SSL(int, BIO_new_bio_pair, (BIO * *bio1, size_t writebuf1, BIO** bio2, size_t writebuf2),
          (bio1, writebuf1, bio2, writebuf2))
AIRET_SSL(int, BIO_read, (BIO * b, void* data, int dlen), (b, data, dlen))
AIRET_SSL(int, BIO_write, (BIO * b, const void* data, int dlen), (b, data, dlen))
AIRET_SSL(void, CRYPTO_free, (void* ptr, const char* file, int line), (ptr, file, line))
AIRET_SSL(void, ERR_clear_error, (void), ())
AIRET_SSL(unsigned long, ERR_get_error, (void), ())
AIRET_SSL(const char*, ERR_reason_error_string, (unsigned long e), (e))
AIRET_SSL(X509*, X509_STORE_CTX_get_current_cert, (const X509_STORE_CTX* ctx), (ctx))
AIRET_SSL(int, X509_STORE_CTX_get_error_depth, (const X509_STORE_CTX* ctx), (ctx))
AIRET_SSL(void*, X509_STORE_CTX_get_ex_data, (const X509_STORE_CTX* ctx, int idx), (ctx, idx))
AIRET_SSL(int, X509_check_host,
          (X509 * x, const char* chk, size_t chklen, unsigned int flags, char** peername),
          (x, chk, chklen, flags, peername))
AIRET_SSL(int, X509_check_ip_asc, (X509 * x, const char* ipasc, unsigned int flags),
          (x, ipasc, flags))

// libssl: contexts, connections, methods.
AIRET_SSL(long, SSL_CTX_ctrl, (SSL_CTX * ctx, int cmd, long larg, void* parg),
          (ctx, cmd, larg, parg))
AIRET_SSL(void, SSL_CTX_free, (SSL_CTX * ctx), (ctx))
AIRET_SSL(void*, SSL_CTX_get_default_passwd_cb_userdata, (SSL_CTX * ctx), (ctx))
AIRET_SSL(void*, SSL_CTX_get_ex_data, (const SSL_CTX* ssl, int idx), (ssl, idx))
AIRET_SSL(SSL_verify_cb, SSL_CTX_get_verify_callback, (const SSL_CTX* ctx), (ctx))
AIRET_SSL(int, SSL_CTX_load_verify_locations,
          (SSL_CTX * ctx, const char* CAfile, const char* CApath), (ctx, CAfile, CApath))
AIRET_SSL(SSL_CTX*, SSL_CTX_new, (const SSL_METHOD* meth), (meth))
AIRET_SSL(void, SSL_CTX_set_default_passwd_cb_userdata, (SSL_CTX * ctx, void* u), (ctx, u))
AIRET_SSL(int, SSL_CTX_set_default_verify_paths, (SSL_CTX * ctx), (ctx))
AIRET_SSL(int, SSL_CTX_set_ex_data, (SSL_CTX * ssl, int idx, void* data), (ssl, idx, data))
AIRET_SSL(uint64_t, SSL_CTX_set_options, (SSL_CTX * ctx, uint64_t op), (ctx, op))
AIRET_SSL(void, SSL_CTX_set_verify, (SSL_CTX * ctx, int mode, SSL_verify_cb callback),
          (ctx, mode, callback))
AIRET_SSL(int, SSL_accept, (SSL * ssl), (ssl))
AIRET_SSL(int, SSL_connect, (SSL * ssl), (ssl))
AIRET_SSL(long, SSL_ctrl, (SSL * ssl, int cmd, long larg, void* parg), (ssl, cmd, larg, parg))
AIRET_SSL(void, SSL_free, (SSL * ssl), (ssl))
AIRET_SSL(int, SSL_get_error, (const SSL* s, int ret_code), (s, ret_code))
AIRET_SSL(void*, SSL_get_ex_data, (const SSL* ssl, int idx), (ssl, idx))
AIRET_SSL(int, SSL_get_ex_data_X509_STORE_CTX_idx, (void), ())
AIRET_SSL(int, SSL_get_shutdown, (const SSL* ssl), (ssl))
AIRET_SSL(int, SSL_get_verify_mode, (const SSL* s), (s))
AIRET_SSL(SSL*, SSL_new, (SSL_CTX * ctx), (ctx))
AIRET_SSL(int, SSL_read, (SSL * ssl, void* buf, int num), (ssl, buf, num))
AIRET_SSL(void, SSL_set_bio, (SSL * s, BIO* rbio, BIO* wbio), (s, rbio, wbio))
AIRET_SSL(int, SSL_set_ex_data, (SSL * ssl, int idx, void* data), (ssl, idx, data))
AIRET_SSL(void, SSL_set_verify, (SSL * s, int mode, SSL_verify_cb callback), (s, mode, callback))
AIRET_SSL(int, SSL_write, (SSL * ssl, const void* buf, int num), (ssl, buf, num))
AIRET_SSL(const SSL_METHOD*, TLS_client_method, (void), ())
AIRET_SSL(const SSL_METHOD*, TLS_method, (void), ())
AIRET_SSL(const SSL_METHOD*, TLS_server_method, (void), ())

}  // extern "C"
