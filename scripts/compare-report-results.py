#!/usr/bin/env python3
"""Compares the results.json of two report folders (issue 30, "keep behaviour bit for bit"):
every value must be equal after leaving out the timings and normalising what names the run
rather than the result (the output folder, the cache keys, which include the toolkit's git hash,
and the binary's path). Exit 1 when a value differs.
Usage: scripts/compare-report-results.py REPORT_A REPORT_B"""
import json, re, sys
A, B = sys.argv[1], sys.argv[2]
a=json.load(open(A+'/results.json')); b=json.load(open(B+'/results.json'))
def norm(x, root):
    if isinstance(x,str):
        x=x.replace(root,'OUT'); x=re.sub(r'-[0-9a-f]{16}','-HASH',x); x=re.sub(r'git [0-9a-f]{7}','git G',x)
        x=re.sub(r'/tmp/(base|new)/ccnbd2?','BIN',x)
    return x
timing=re.compile(r'(wall|_s$|seconds|time_utc|timing|per_second|per_cpu_second)')
out=[]
def walk(x,y,path=''):
    if isinstance(x,dict) and isinstance(y,dict):
        for k in sorted(set(x)|set(y)):
            if timing.search(k): continue
            walk(x.get(k),y.get(k),path+'/'+k)
    elif isinstance(x,list) and isinstance(y,list) and len(x)==len(y):
        for i,(u,v) in enumerate(zip(x,y)): walk(u,v,path+f'[{i}]')
    elif norm(x,A)!=norm(y,B): out.append((path,str(x)[:90],str(y)[:90]))
walk(a,b)
n=[0]
def count(x):
    if isinstance(x,dict): [count(v) for v in x.values()]
    elif isinstance(x,list): [count(v) for v in x]
    else: n[0]+=1
count(a)
print(f"{n[0]} values compared (timings left out, paths, cache hashes and the git hash normalised): {len(out)} differ")
for o in out[:30]: print(o)
sys.exit(1 if out else 0)
