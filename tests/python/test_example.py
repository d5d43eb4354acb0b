"""python/examples/attack_episode.py runs as documented and records what it prints."""
import os
import sqlite3
import subprocess
import sys

from conftest import SOURCE_DIR


def test_example_drives_an_attacked_episode_and_records_it(tmp_db):
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "python/examples/attack_episode.py"), "--db", tmp_db,
                        "--agents", "10", "--horizon", "50"], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    assert "victims: " in r.stdout and "attacked steps: " in r.stdout
    attacked = int(r.stdout.split("attacked steps: ")[1].split()[0])
    db = sqlite3.connect(tmp_db)
    assert db.execute("SELECT COUNT(*) FROM attack_steps").fetchone()[0] == attacked
    assert db.execute("SELECT status FROM runs").fetchone()[0] == "completed"
    assert db.execute("SELECT COUNT(*) FROM trajectories").fetchone()[0] == \
        db.execute("SELECT SUM(length_steps) FROM agent_episodes").fetchone()[0]
