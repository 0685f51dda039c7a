#!/usr/bin/env bash
# Regenerates the RDF/XML copies (Protégé's default format) of the Turtle ontology and store:
#   ontology/airet.ttl      -> ontology/rdfxml/airet.rdf
#   worlds/airlab/NAME.ttl  -> worlds/airlab/rdfxml/NAME.rdf
# with rapper (Debian package raptor2-utils). Turtle is the canonical source: edit it, then run
# this script. `--check` only verifies that every copy holds exactly the triples of its source
# (exit 1 naming the stale copies). Run from anywhere.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: $0 [--check]" >&2; exit 2 ;;
esac

if ! command -v rapper >/dev/null 2>&1; then
  echo "make-rdfxml: rapper not found; install it with: apt-get install raptor2-utils" >&2
  exit 1
fi

# Sorted N-Triples of a file (blank-node-free files compare exactly).
triples() { rapper -q -i "$1" -o ntriples "$2" | LC_ALL=C sort -u; }

pairs=("$root/ontology/airet.ttl" "$root/ontology/rdfxml/airet.rdf")
for ttl in "$root"/worlds/airlab/*.ttl; do
  pairs+=("$ttl" "$root/worlds/airlab/rdfxml/$(basename "${ttl%.ttl}").rdf")
done

stale=0
for ((i = 0; i < ${#pairs[@]}; i += 2)); do
  ttl="${pairs[i]}" rdf="${pairs[i + 1]}"
  rapper -q -c -i turtle "$ttl"  # syntax check; rapper prints the error with its line
  if [ "$check" -eq 1 ]; then
    if [ ! -f "$rdf" ] || ! cmp -s <(triples turtle "$ttl") <(triples rdfxml "$rdf"); then
      echo "make-rdfxml: ${rdf#"$root"/} is stale (run scripts/make-rdfxml.sh)" >&2
      stale=1
    fi
    continue
  fi
  mkdir -p "$(dirname "$rdf")"
  tmp="$(mktemp "$rdf.XXXXXX")"
  # Absolute IRIs (no xml:base tied to this machine's paths); the Turtle prefixes are kept.
  rapper -q -i turtle -o rdfxml-abbrev -f relativeURIs=0 "$ttl" >"$tmp"
  if ! cmp -s <(triples turtle "$ttl") <(triples rdfxml "$tmp"); then
    rm -f "$tmp"
    echo "make-rdfxml: the RDF/XML of ${ttl#"$root"/} does not round-trip" >&2
    exit 1
  fi
  chmod 644 "$tmp"
  mv "$tmp" "$rdf"
  echo "make-rdfxml: ${rdf#"$root"/} ($(triples turtle "$ttl" | wc -l) triples)"
done
exit "$stale"
