#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Medians per configuration of a tests/bench/gui_at_scale.sh log: gui_at_scale_summary.py LOG
import re,sys,statistics as st
runs={}
cur=None
for line in open(sys.argv[1]):
    m=re.match(r'=== run (\d+) (\S+) \S+ load (\S+)',line)
    if m: cur=m.group(2); runs.setdefault(cur,[]).append({'load':float(m.group(3))}); continue
    if cur is None: continue
    d=runs[cur][-1]
    for k,v in re.findall(r'(\w+)=([0-9.]+)',line):
        key=('h_' if line.startswith('headless') else 'g_' if line.startswith('gui_ms') else 's_' if line.startswith('sim_thread') else 'c_' if line.startswith('cpu') else '')+k
        try: d[key]=float(v)
        except: pass
for cfg,rs in runs.items():
    print(cfg, len(rs), 'runs')
    keys=sorted(set().union(*[r.keys() for r in rs]))
    for k in keys:
        vals=[r[k] for r in rs if k in r]
        print(f"  {k:28s} median={st.median(vals):9.2f}  all={vals}")
