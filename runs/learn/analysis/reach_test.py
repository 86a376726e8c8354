# Bounds v2 (2026-12-13): is the sideways cap the leg IK's reach? dynamicRewards set, left 10 s, 4 trials, fast:
# (a) as learned, step_y sweep; (b) torso lower; (c) the IK's leg dimensions set to the simulated
# Nao's (thigh 120, tibia 100, hips 110 mm apart) instead of the real Nao's (100, 102.75, 100).
# Run from the repository root (after scripts/setup): python3 runs/learn/analysis/reach_test.py
import re, json, subprocess
src=open('params/sets/dynamicRewards.toml').read()
def setkey(s,k,v): return re.sub(rf'^{k} = [^ #]+', f'{k} = {v}', s, flags=re.M)
def speed(t, d='left'):
    open('/tmp/holowalk-reach.toml','w').write(t.replace('name = "dynamicRewards"','name = "reach"'))
    out=subprocess.run(['nice','build/app/holowalk','speed','--walk','/tmp/holowalk-reach.toml','--direction',d,'--trials','4','--json'],capture_output=True,text=True).stdout
    j=json.loads(out.strip().splitlines()[-1]); return f"{j['mean_speed_m_s']:.3f}/{j['falls']}"
variants={'as learned':{}, 'torso 160':{'torso_height_mm':160}, 'torso 140':{'torso_height_mm':140},
          'sim IK dims':{'ik_thigh_mm':120,'ik_tibia_mm':100,'ik_hip_separation_mm':110}}
steps=[120,160,200,240,280]
print('variant', *steps, 'forward (as learned step_x)')
for name,kv in variants.items():
    base=src
    for k,v in kv.items(): base=setkey(base,k,v)
    print(name, *[speed(setkey(base,'max_step_y_mm',sy)) for sy in steps], speed(base,'forward'), flush=True)
