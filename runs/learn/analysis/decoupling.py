# Bounds v2 (2026-12-13): forward, backward and sideways speed (fast, 10 s, 6 trials) of the dynamicRewards
# set with max_step_x_mm changed (everything else as learned): sideways does not depend on it.
# Run from the repository root: python3 runs/learn/analysis/decoupling.py
import re, json, subprocess
src = open('params/sets/dynamicRewards.toml').read()
def setkey(s, k, v): return re.sub(rf'^{k} = [^ #]+', f'{k} = {v}', s, flags=re.M)
def speed(text, d):
    open('/tmp/holowalk-decoupling.toml', 'w').write(text.replace('name = "dynamicRewards"', 'name = "decoupling"'))
    out = subprocess.run(['nice', 'build/app/holowalk', 'speed', '--walk', '/tmp/holowalk-decoupling.toml',
                          '--direction', d, '--trials', '6', '--json'], capture_output=True, text=True).stdout
    j = json.loads(out.strip().splitlines()[-1]); return f"{j['mean_speed_m_s']:.3f} ({j['falls']} falls)"
print('max_step_x_mm  forward  backward  left')
for sx in [None, 110, 83]:
    text = src if sx is None else setkey(src, 'max_step_x_mm', sx)
    print(sx or 'as learned', *[speed(text, d) for d in ['forward', 'backward', 'left']], flush=True)
