# airetd configuration (YAML). Every key is optional; the command line overrides the file.
# Relative paths are taken from this file's folder. An unknown key or a wrong value stops airetd
# with "airetd.yaml:LINE: what is wrong".
listen: 127.0.0.1:8787          # loopback by default; 0.0.0.0:8787 opens it to the network
kb:                             # as `airet --kb`: the ontology, then the store
  - /usr/share/airet/ontology
  - /usr/share/airet/worlds/airlab
journal: /var/lib/airetd/airlab.journal   # updates, fsync'd before they are answered
token_file: /etc/airetd/tokens  # one bearer token a line; chmod 600, owned by the airetd user
open_reads: false               # true: reason, knowledge reads, events, metrics without a token
threads: 2                      # io threads (connections are coroutines, not threads)
# port_file: /run/airetd/port   # the bound port, written once listening (useful with port 0)
limits:
  body_bytes: 65536             # larger bodies: 413
  header_bytes: 8192            # larger headers: 431
  request_timeout_ms: 10000     # to receive a whole request once it has begun
  idle_timeout_ms: 60000        # a keep-alive connection without a request is closed
  drain_timeout_ms: 10000       # SIGTERM: longest wait for requests in flight
  max_connections: 10000
# tls:                          # HTTPS when both are given (PEM files; the key readable by airetd)
#   certificate: /etc/airetd/cert.pem
#   key: /etc/airetd/key.pem
