#!/usr/bin/env bash
# Fetch and unpack Debian's LAMMPS source package, without touching the system's apt set-up.
#
#   tools/get-lammps-source.sh DEST [SUITE]
#
# DEST   folder that receives the unpacked tree (DEST/lammps-<version>/) and apt's private state.
# SUITE  Debian suite to take the source from; default: this machine's release (bookworm gives
#        LAMMPS 29Sep2021 Update 2, trixie gives 4Feb2025).
#
# The deb-src entries are derived from the machine's own apt sources (one-line sources.list and
# deb822 *.sources files), so no archive host is written here. A private apt configuration under
# DEST/apt holds the source indices; /etc/apt is never modified. Prints the tree's path on stdout.
set -euo pipefail

dest=$(mkdir -p "$1" && cd "$1" && pwd)
. /etc/os-release
host_suite=${VERSION_CODENAME:?cannot read VERSION_CODENAME from /etc/os-release}
suite=${2:-$host_suite}

tree=$(ls -d "$dest"/lammps-*/ 2>/dev/null | head -n 1 || true)
if [ -n "$tree" ] && [ -f "$tree/src/version.h" ]; then
  echo "${tree%/}"
  exit 0
fi

apt_dir=$dest/apt
mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/parts" "$dest/download"
list=$apt_dir/sources.list
: > "$list"

# One-line format: "deb [opts] URI suite comp..." -> "deb-src [opts] URI suite comp..."
oneline_files=$(ls /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null || true)
for f in $oneline_files; do
  awk -v host="$host_suite" -v want="$suite" '
    $1 == "deb" {
      opts = ""; i = 2
      if ($2 ~ /^\[/) { while (i <= NF) { opts = opts (opts == "" ? "" : " ") $i; if ($i ~ /\]$/) { i++; break } i++ } }
      uri = $i; s = $(i + 1)
      if (s != host) next           # the main suite only; -updates/-security follow it
      comps = ""; for (k = i + 2; k <= NF; k++) comps = comps " " $k
      print "deb-src " (opts == "" ? "" : opts " ") uri " " want comps
    }' "$f" >> "$list"
done

# deb822 format: stanzas with Types/URIs/Suites/Components/Signed-By.
deb822_files=$(ls /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
for f in $deb822_files; do
  awk -v host="$host_suite" -v want="$suite" '
    function flush() {
      if (types ~ /(^| )deb( |$)/ && enabled != "no" && uris != "") {
        n = split(suites, s, " ")
        for (k = 1; k <= n; k++) if (s[k] == host) {
          m = split(uris, u, " ")
          for (j = 1; j <= m; j++)
            print "deb-src " (key != "" ? "[signed-by=" key "] " : "") u[j] " " want " " comps
        }
      }
      types = uris = suites = comps = key = enabled = ""
    }
    /^[ \t]*#/ { next }
    /^[ \t]*$/ { flush(); next }
    /^[ \t]/   { next }                      # continuation line (inline key)
    {
      field = tolower($1); sub(/:$/, "", field)
      val = $0; sub(/^[^:]*:[ \t]*/, "", val)
      if (field == "types") types = val
      else if (field == "uris") uris = val
      else if (field == "suites") suites = val
      else if (field == "components") comps = val
      else if (field == "enabled") enabled = tolower(val)
      else if (field == "signed-by" && val ~ /^\//) key = val
    }
    END { flush() }' "$f" >> "$list"
done

if [ ! -s "$list" ]; then
  echo "get-lammps-source: found no 'deb' entry for suite '$host_suite' in /etc/apt" >&2
  exit 1
fi

aptopts=(-o "Dir::Etc::SourceList=$list" -o "Dir::Etc::SourceParts=$apt_dir/parts"
         -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache"
         -o "APT::Get::List-Cleanup=0" -o "Debug::NoLocking=1")
echo "get-lammps-source: source indices for '$suite' from $(wc -l < "$list") derived entries" >&2
apt-get "${aptopts[@]}" update -qq >&2
# A suite's index may name a .dsc the archive no longer has; the orig tarball is all we need.
(cd "$dest/download" && apt-get "${aptopts[@]}" source --download-only lammps >&2) || true
orig=$(ls "$dest"/download/lammps_*.orig.tar.* 2>/dev/null | head -n 1 || true)
if [ -z "$orig" ]; then
  echo "get-lammps-source: could not download the lammps source package from suite '$suite'" >&2
  exit 1
fi
echo "get-lammps-source: unpacking $(basename "$orig")" >&2
tar -xf "$orig" -C "$dest"
rm -f "$dest"/download/*.debian.tar.* "$dest"/download/*.dsc
tree=$(ls -d "$dest"/lammps-*/ 2>/dev/null | head -n 1)
# keep the tarball only until the tree is complete
[ -f "$tree/src/version.h" ] && rm -f "$orig"
echo "${tree%/}"
