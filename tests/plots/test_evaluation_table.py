"""scripts/evaluation_table.py on a hand-made `unpile evaluate` folder: the
sets with MPC > 0 and with a support counted, MSE(cost) over the supported
sets computed by hand."""
import pathlib
import subprocess

REPO = pathlib.Path(__file__).resolve().parents[2]
SUMMARY = """model,learner,kind,sets,pairs,success_rate,balanced_error_rate,false_positive_rate,true_positive_rate,\
average_entropy,mse_cost_model,mse_cost_random,mse_cost_highest
m/rf.model,rf,all,3,6,0.5,0.25,0,1,0.1,0.333333,1.666667,0
m/rf.model,rf,box,3,6,0.5,0.25,0,1,0.1,0.333333,1.666667,0
"""
# Set 0: no support. Set 1: a support, least cost 0, the model pays 1, random 2.
# Set 2: a mutual support, least cost 1, random pays 1 more.
SETS = """model,pile,kind,set,objects,entropy,balanced_error_rate,success_rate,least_cost,model_cost,random_cost,\
highest_cost
m/rf.model,box-1,box,0,2,0,0,1,0,0,0,0
m/rf.model,box-1,box,1,2,0,0,1,0,1,2,0
m/rf.model,box-1,box,2,2,0,0,1,1,1,2,1
"""
DATA = """pile,kind,set,x,y,label
box-1,box,0,A,B,0
box-1,box,0,B,A,0
box-1,box,1,A,B,1
box-1,box,1,B,A,0
box-1,box,2,A,B,1
box-1,box,2,B,A,1
"""


def test_counts_and_mse_over_the_supported_sets(tmp_path):
    (tmp_path / "summary.csv").write_text(SUMMARY)
    (tmp_path / "sets.csv").write_text(SETS)
    (tmp_path / "data.csv").write_text(DATA)
    out = subprocess.run(["/usr/bin/python3", str(REPO / "scripts" / "evaluation_table.py"), str(tmp_path),
                          str(tmp_path / "data.csv")], check=True, capture_output=True, text=True, timeout=60).stdout
    lines = out.splitlines()
    assert len(lines) == 4
    # sets 3, MPC > 0 in 1, 2 supported; over those: model (1 + 0) / 2, random (4 + 1) / 2, highest 0
    expected = "| 3 | 1 | 0.500 | 0.250 | 0.333 | 1.667 | 0.000 | 2 | 0.500 | 2.500 | 0.000 |"
    assert lines[2] == "| rf | all " + expected
    assert lines[3] == "| rf | box " + expected
