#!/usr/bin/env bash
# Installs the Debian 12 packages of a list that are missing:
#   bash envs/setup.sh                                 envs/debian-packages.txt (what tests need)
#   bash envs/setup.sh envs/debian-packages-slurm.txt  an optional list (a one-node SLURM:
#                                                      envs/slurm-local/start.sh asks for it)
# Idempotent: when everything is installed it only asks dpkg and returns (well under a second).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
list="${1:-$here/debian-packages.txt}"
if [[ ! -r $list ]]; then
  echo "setup.sh: cannot read the package list $list" >&2
  exit 1
fi
name="${1:-envs/debian-packages.txt}"

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "setup.sh: dpkg-query not found: this script is for Debian 12;" \
       "elsewhere use envs/environment.yml (conda)" >&2
  exit 1
fi

mapfile -t wanted < <(sed -e 's/#.*//' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' "$list" | grep -v '^$')
if ((${#wanted[@]} == 0)); then
  echo "setup.sh: no packages listed in $list" >&2
  exit 1
fi

# Names of the listed packages that are installed (status "ii", "hi", ...: second letter 'i').
installed_list() {
  dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${wanted[@]}" 2>/dev/null |
    awk 'substr($2, 2, 1) == "i" { print $1 }' || true
}

missing_list() {
  local -A have=()
  local p
  while read -r p; do [[ -n "$p" ]] && have["$p"]=1; done < <(installed_list)
  for p in "${wanted[@]}"; do [[ -n "${have[$p]:-}" ]] || echo "$p"; done
}

mapfile -t missing < <(missing_list)
if ((${#missing[@]} == 0)); then
  echo "setup.sh: all ${#wanted[@]} packages of $name are installed; nothing to do"
  exit 0
fi

echo "setup.sh: missing ${#missing[@]} of ${#wanted[@]} packages: ${missing[*]}"
sudo=()
if ((EUID != 0)); then
  if command -v sudo >/dev/null 2>&1; then
    sudo=(sudo)
  else
    echo "setup.sh: not root and sudo not found; install as root:" \
         "apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

echo "setup.sh: running ${sudo[*]:+${sudo[*]} }apt-get update"
"${sudo[@]}" apt-get update
echo "setup.sh: installing ${missing[*]}"
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"

mapfile -t still < <(missing_list)
if ((${#still[@]} != 0)); then
  echo "setup.sh: still missing after apt-get install: ${still[*]}" >&2
  exit 1
fi
echo "setup.sh: installed ${missing[*]}"
