# Bounds v2 (2026-12-13): course fitness of the dynamicRewards set with max_step_x reduced (forward slowed
# toward the sideways speed), under the run's final weights, 12 seeds each.
# Run from the repository root (after scripts/setup): python3 runs/learn/analysis/balance_experiment.py
import re, json, subprocess, statistics, sys
src=open('params/sets/dynamicRewards.toml').read()
def setkey(s,k,v): return re.sub(rf'^{k} = [^ #]+', f'{k} = {v}', s, flags=re.M)
w={"forward":0.273512,"backward":0.277855,"sideways":0.448633}
for sx in [None, 110, 83]:
    text=src if sx is None else setkey(src,'max_step_x_mm',sx)
    fits=[];d=[]
    for seed in range(1,13):
        job={"task":"dynamicRewards","set":text,"seed":seed,"trials":1,"profile":"fast","weights":w,"generation":0,"index":0}
        out=subprocess.run(['nice','build/app/holowalk','evaluate'],input=json.dumps(job),capture_output=True,text=True)
        r=json.loads(out.stdout); fits.append(r['fitness']); d.append(r['directional'])
    m=lambda k: statistics.mean(x[k] for x in d)
    print(f"max_step_x {sx or 'as learned (130.8)'}: fitness {statistics.mean(fits):.3f} (se {statistics.stdev(fits)/12**.5:.3f}); 7 s walks fwd {m('forward_m'):.3f} bwd {m('backward_m'):.3f} side {m('sideways_m'):.3f} m", flush=True)
