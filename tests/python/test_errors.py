"""Errors are Python exceptions (starling.Error, starling.ConfigError for a file or key at fault)
carrying the message the CLI prints after "starling COMMAND: "."""

import pytest

import starling

SYNTHETIC = "configs/scenarios/synthetic-1.yaml"


def cli_message(cli, *args):
    done = cli(*args, check=False)
    assert done.returncode == 1, done.stderr
    line = done.stderr.strip().splitlines()[-1]
    prefix = f"starling {args[0]}: "
    assert line.startswith(prefix)
    return line[len(prefix):]


@pytest.mark.parametrize("cli_args,call", [
    (["plan", SYNTHETIC, "--algorithm", "no-such"], lambda: starling.plan(SYNTHETIC, "no-such")),
    (["plan", "configs/scenarios/missing.yaml"],
     lambda: starling.plan("configs/scenarios/missing.yaml")),
    (["plan", SYNTHETIC, "--encoding", "no-such"],
     lambda: starling.plan(SYNTHETIC, encoding="no-such")),
    (["plan", SYNTHETIC, "--mode", "fast"], lambda: starling.plan(SYNTHETIC, mode="fast")),
    (["run", "configs/experiments/missing.yaml"],
     lambda: starling.run("configs/experiments/missing.yaml")),
    (["stats", "/nonexistent/results"], lambda: starling.load_results("/nonexistent/results")),
])
def test_same_message_as_the_cli(cli, cli_args, call):
    expected = cli_message(cli, *cli_args)
    with pytest.raises(starling.Error) as caught:
        call()
    assert str(caught.value) == expected


def test_config_errors_are_config_errors(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nruns: 1\ntermination: {iterations: 1}\n"
                   "problems: [{name: sphere, dimension: 2}]\n"
                   "algorithms: [{name: pso, population: -3}]\n")
    with pytest.raises(starling.ConfigError, match=r"bad\.yaml.*population.*out of range"):
        starling.run(bad, out=tmp_path / "out")
    assert issubclass(starling.ConfigError, starling.Error)
    assert issubclass(starling.Error, RuntimeError)


def test_bad_keyword_arguments():
    with pytest.raises(starling.ConfigError, match="'spso' has no parameter 'particles'"):
        starling.plan(SYNTHETIC, particles=10)
    with pytest.raises(starling.ConfigError, match="population.*out of range"):
        starling.plan(SYNTHETIC, population=1)
    with pytest.raises(starling.ConfigError, match="population.*expected an integer"):
        starling.plan(SYNTHETIC, population=10.5)
    with pytest.raises(starling.ConfigError, match="update.*unknown value 'sometimes'"):
        starling.plan(SYNTHETIC, update="sometimes")
    with pytest.raises(starling.ConfigError, match="iterations.*expected an integer >= 1"):
        starling.plan(SYNTHETIC, iterations=0)
    with pytest.raises(starling.ConfigError, match="encoding_params.*has no parameter"):
        starling.plan(SYNTHETIC, encoding_params={"nope": 1})
