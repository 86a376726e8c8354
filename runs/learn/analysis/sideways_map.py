# Bounds v2 (2026-12-13): sideways speed (left, 10 s, 4 trials, fast) of the dynamicRewards set over a grid of
# phase_length_s x max_step_y_mm (everything else as learned); prints speed and falls.
# Run from the repository root (after scripts/setup): python3 runs/learn/analysis/sideways_map.py
import re, json, subprocess, sys
src=open('params/sets/dynamicRewards.toml').read()
def setkey(s,k,v): return re.sub(rf'^{k} = [^ #]+', f'{k} = {v}', s, flags=re.M)
phases=[0.10,0.14,0.188,0.25]; steps=[80,120,160,200,240]
print('phase_s \\ step_y_mm', *steps)
for ph in phases:
    row=[]
    for sy in steps:
        t=setkey(setkey(src,'phase_length_s',ph),'max_step_y_mm',sy).replace('name = "dynamicRewards"','name = "map"')
        open('/tmp/holowalk-map.toml','w').write(t)
        out=subprocess.run(['nice','build/app/holowalk','speed','--walk','/tmp/holowalk-map.toml','--direction','left','--trials','4','--json'],capture_output=True,text=True).stdout
        j=json.loads(out.strip().splitlines()[-1])
        row.append(f"{j.get('speed_m_s',j.get('mean_speed_m_s',0)):.3f}/{j.get('falls',j.get('fallen',''))}")
    print(ph, *row, flush=True)
