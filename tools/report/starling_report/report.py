"""Assembles the report: figures into REPORT_DIR/figures/, then index.html and README.md with the
experiment summary, the statistics tables and every figure with its caption."""
import datetime
import functools
import json
import math
import os

import numpy as np

from . import document as doc
from .boxplot import boxplot_figure
from .convergence import convergence_figure
from .html_page import render_html
from .interactive_view import interactive_view_page, plotly_available, write_plotly_script
from .markdown_page import render_markdown
from .parallel import Job, Shared, run_jobs
from .problem_kinds import final_error, is_uav_path, known_optimum
from .side_view import side_view_figure
from .starling_stats import starling_stats_markdown
from .statistics import ALPHA, format_like, format_number, mean_text, paper_table
from .style import Palette, apply_style, safe_stem
from .terrain import MetadataError, scene_from_metadata
from .top_view import best_run, shown_runs, top_view_figure
from .view_3d import view_3d_figure

MAX_LISTED = 40  # missing cells or infeasible runs listed before "... and N more"


# Seconds of a figure of each kind for the 8 problems of the paper's Table 1, PNG and PDF: which
# figures the workers start first (parallel.Job.cost).
FIGURE_COST = {convergence_figure: 1.5, boxplot_figure: 1.2, top_view_figure: 0.8,
               view_3d_figure: 0.7, side_view_figure: 0.3}


def best_fitness_of(run):
    return run.best_fitness


def final_error_of(optima, run):
    return final_error(run, optima[run.problem])


class Report:
    def __init__(self, results, report_dir, stats_mode="auto", log=None):
        self.results = results
        self.report_dir = report_dir
        self.stats_mode = stats_mode
        self.log = log or (lambda message: None)
        self.palette = Palette(results.algorithms)
        self.notices = []  # problems met while drawing, shown on the page and printed
        self.stems = set()
        self.figures = []  # FigureFile, in page order
        self.problems = [p for p in results.problems if results.runs_of_problem(p)]
        self.optima = {}
        for p in self.problems:
            value, _ = known_optimum(results.problem_info[p], results.runs_of_problem(p))
            if value is not None:
                self.optima[p] = value

    # ---- helpers -------------------------------------------------------------------------
    def _stem(self, text):
        stem = base = safe_stem(text)
        k = 2
        while stem in self.stems:
            stem, k = f"{base}-{k}", k + 1
        self.stems.add(stem)
        return stem

    def _keep(self, figure_file):
        if figure_file is not None:
            self.figures.append(figure_file)
            self.log(f"wrote {os.path.join(self.report_dir, figure_file.png)} (+ PDF)")
        return figure_file

    def _values(self, value_of):
        def values(problem, algorithm):
            return {r.run: value_of(r) for r in self.results.runs_of(problem, algorithm)}
        return values

    # ---- figures -------------------------------------------------------------------------
    def draw_figures(self, jobs=1, start_method=None, meanwhile=None):
        """Draws every figure and interactive page, with up to `jobs` worker processes. The plan
        (file names, notices, page order) is made here in one pass; each step's follow-up runs
        in plan order once its figure is drawn, so that the report does not depend on `jobs`.
        meanwhile() runs here while the workers draw (parallel.run_jobs)."""
        steps = self.plan_figures()  # [(Job or None, then)]
        pending = iter(steps)

        def done(index, value):
            # The steps without a job (notices) up to this job's step, then the job's own.
            for job, then in pending:
                if job is None:
                    then()
                    continue
                then(value)
                return

        run_jobs([job for job, _ in steps if job is not None], jobs,
                 shared={"results": self.results}, on_done=done, initialiser=apply_style,
                 start_method=start_method, meanwhile=meanwhile)
        for _, then in pending:  # the notices after the last job
            then()

    def plan_figures(self):
        """The figures and pages in page order, as steps (job, then): a Job draws a figure in a
        worker and then(value) follows its result up here (keeps the FigureFile, logs); a step
        without a job (None) only has then(), which adds a notice. File names (stems) are given
        out here, in the order of the steps."""
        r, palette = self.results, self.palette
        results = Shared("results")
        steps = []

        def figure(function, *args, then=None):
            def keep(value):
                self._keep(value)
                if then is not None:
                    then(value)
            steps.append((Job(function, args, FIGURE_COST.get(function, 1.0)), keep))

        def notice(text):
            steps.append((None, lambda: self.notices.append(text)))

        convergence = []
        kinds = [("iteration", "convergence-iterations", None),
                 ("evaluations", "convergence-evaluations", None)]
        if self.optima:
            kinds.append(("evaluations", "error-convergence-evaluations", self.optima))
        for axis, stem, optimum in kinds:
            problems = self.problems if optimum is None else list(optimum)
            figure(convergence_figure, results, palette, problems, axis, self.report_dir,
                   self._stem(stem), optimum, then=convergence.append)

        def convergence_notice():
            if not any(convergence):
                self.notices.append("No run has a convergence trace: the convergence figures "
                                    "are left out.")
        steps.append((None, convergence_notice))
        figure(boxplot_figure, results, palette, self.problems, best_fitness_of,
               self.report_dir, self._stem("boxplot-fitness"), "Final best fitness",
               "Final best fitness of every run, per problem and algorithm (box: quartiles, line: "
               "median, whiskers: 1.5 × IQR, dots: outliers). (+k ∞) under an algorithm: k runs "
               "without a finite value, which are not drawn.")
        if self.optima:
            figure(boxplot_figure, results, palette, list(self.optima),
                   functools.partial(final_error_of, self.optima), self.report_dir,
                   self._stem("boxplot-error"), "Final error  f − f*",
                   "Final error to the known optimum of every run (log scale; errors below 1e-8 "
                   "count as 0 and are not drawn on the log axis; (+k ∞): k runs without a finite "
                   "value).", True)
        self.path_figures = []  # (problem, [FigureFile])
        self.interactive_views = []  # (problem, page file, [algorithm])
        plotly_said = False  # the shared script planned, or its absence noticed
        for p in self.problems:
            info = r.problem_info[p]
            if not is_uav_path(info):
                continue
            try:
                scene = scene_from_metadata(p, info.metadata, info.file)
            except MetadataError as e:
                notice(f"{e}; the path figures of {p} are left out.")
                continue
            top_stem = self._stem(f"topview-{p}")
            shown = shown_runs(r, p)
            if not shown:
                notice(f"No run of problem {p} has a path in its solution: its path figures "
                       f"are left out.")
                continue
            drawn = []
            self.path_figures.append((p, drawn))
            figure(top_view_figure, results, scene, palette, self.report_dir, top_stem,
                   then=drawn.append)
            overall = best_run(list(shown.values()))
            colour, marker = palette.colour(overall.algorithm), palette.marker(overall.algorithm)
            figure(view_3d_figure, scene, overall, colour, marker, self.report_dir,
                   self._stem(f"view3d-{p}"), then=drawn.append)
            figure(side_view_figure, scene, overall, colour, marker, self.report_dir,
                   self._stem(f"side-{p}"), then=drawn.append)
            if not plotly_available():
                if not plotly_said:
                    notice("The interactive 3D views need plotly (apt-get install "
                           "python3-plotly): they are left out.")
                    plotly_said = True
                continue
            if not plotly_said:  # plotly.js once for all the pages, which load it
                steps.append((Job(write_plotly_script, (self.report_dir,), 0.1),
                              lambda name: self.log(f"wrote {os.path.join(self.report_dir, name)}")))
                plotly_said = True
            page = f"interactive-{self._stem(p)}.html"

            def page_written(algorithms, problem=p, page=page):
                if algorithms:
                    self.interactive_views.append((problem, page, list(algorithms)))
                    self.log(f"wrote {os.path.join(self.report_dir, page)}")
            steps.append((Job(interactive_view_page, (results, scene, palette, self.report_dir,
                                                       page), 0.2), page_written))
        return steps

    def interactive_blocks(self):
        if not self.interactive_views:
            return []
        blocks = [doc.Heading(2, "Interactive 3D view")]
        for k, (problem, page, algorithms) in enumerate(self.interactive_views):
            blocks.append(doc.InteractiveView(
                problem, page,
                f"terrain, threats at their true heights and the best path of "
                f"{', '.join(algorithms)}; drag to rotate, scroll to zoom, click a legend entry "
                f"to hide or show an algorithm; hover a waypoint for its height above ground "
                f"and its leg's least clearance (no network needed).",
                inline=k == 0))
        return blocks

    # ---- tables --------------------------------------------------------------------------
    def reference_algorithm(self):
        """The algorithm the t-tests compare against: the experiment's statistics.reference
        (docs/experiments.md) when it names one of its algorithms, else the first."""
        settings = self.results.experiment.get("statistics")
        chosen = settings.get("reference") if isinstance(settings, dict) else None
        return chosen if chosen in self.results.algorithms else self.results.algorithms[0]

    def alpha(self):
        settings = self.results.experiment.get("statistics")
        value = settings.get("alpha") if isinstance(settings, dict) else None
        return float(value) if isinstance(value, (int, float)) and 0 < value < 1 else ALPHA

    def paper_table_block(self, caption, problems, value_of, what):
        reference = self.reference_algorithm()
        algorithms = [reference] + [a for a in self.results.algorithms if a != reference]
        algorithms = [a for a in algorithms if any(self.results.runs_of(p, a) for p in problems)]
        table = paper_table(problems, algorithms, self._values(value_of), self.alpha())
        header = [[doc.HeaderCell("Problem")] + [doc.HeaderCell(a, 3) for a in algorithms],
                  [doc.HeaderCell("")] + [doc.HeaderCell(t) for _ in algorithms
                                          for t in ("Mean", "Std", "t-test")]]
        rows = []
        for p in problems:
            row = [doc.Cell(p)]
            for a in algorithms:
                cell = table.cells.get((p, a))
                if cell is None:
                    row += [doc.Cell("—", numeric=True), doc.Cell("—", numeric=True), doc.Cell("—")]
                    continue
                row += [doc.Cell(mean_text(cell), bold=a in table.best.get(p, ()), numeric=True),
                        doc.Cell(format_like(cell.std, cell.mean), numeric=True),
                        doc.Cell(table.tests[(p, a)])]
            rows.append(row)
        notes = [f"Mean and Std (sample standard deviation) of the {what} over the runs; bold: "
                 f"the best mean of the row. t-test: paired t-test (scipy.stats.ttest_rel, runs "
                 f"paired by run index, α = {self.alpha():g}) of {reference} against each algorithm: D+ "
                 f"{reference} is significantly better (lower mean), D- significantly worse, N "
                 f"no significant difference, NA not applicable."]
        if any(not c.all_finite for c in table.cells.values()):
            notes.append("(k/n finite): only k of the n runs have a finite value; Mean and Std "
                         "are over those, the t-test over the pairs where both are finite, and "
                         "an algorithm with fewer finite runs never has the best mean.")
        return doc.Table(caption, header, rows, notes)

    def statistics_blocks(self):
        blocks = [doc.Heading(2, "Statistics")]
        markdown, why_not = (None, "the Python tables were asked for (--stats python)")
        if self.stats_mode != "python":
            markdown, why_not = starling_stats_markdown(self.results.directory)
        if markdown is not None:
            blocks.append(doc.Paragraph(f"Computed by `starling stats {self.results.directory} "
                                        f"--format markdown`."))
            blocks.append(doc.RawMarkdown(markdown, level=3))
        else:
            blocks.append(doc.Heading(3, "Best fitness"))
            blocks.append(self.paper_table_block(
                "Best fitness of the runs, in the paper's layout", self.problems,
                lambda run: run.best_fitness, "best fitness"))
            blocks.append(doc.Paragraph(f"Computed by the report; `starling stats` was not used: "
                                        f"{why_not}."))
        if self.optima:
            blocks.append(doc.Heading(3, "Final error"))
            blocks.append(self.paper_table_block(
                "Final error f − f* to the known optimum (errors below 1e-8 count as 0)",
                list(self.optima), lambda run: final_error(run, self.optima[run.problem]),
                "final error"))
        blocks.append(doc.Heading(3, "Runs"))
        blocks.append(self.runs_table())
        infeasible = self.infeasible_table()
        if infeasible is not None:
            blocks.append(doc.Heading(3, "Runs without a feasible solution"))
            blocks.append(infeasible)
        return blocks

    def runs_table(self):
        r = self.results
        header = [[doc.HeaderCell(t) for t in ("Problem", "Algorithm", "Runs", "Feasible", "Best",
                                               "Median", "Worst", "Evaluations (mean)",
                                               "Wall time (s, mean)")]]
        rows = []
        for p in r.problems:
            for a in r.algorithms:
                runs = r.runs_of(p, a)
                if not runs and not any(m.problem == p and m.algorithm == a for m in r.missing):
                    continue
                values = np.array([x.best_fitness for x in runs], dtype=float)
                evaluations = [x.evaluations for x in runs if isinstance(x.evaluations, (int, float))]
                seconds = [x.wall_seconds for x in runs if isinstance(x.wall_seconds, (int, float))]
                rows.append([
                    doc.Cell(p), doc.Cell(a),
                    doc.Cell(f"{len(runs)}/{r.runs_per_cell}", numeric=True),
                    doc.Cell(str(sum(1 for x in runs if x.feasible)), numeric=True),
                    doc.Cell(format_number(float(values.min())) if runs else "—", numeric=True),
                    doc.Cell(format_number(float(np.median(values))) if runs else "—", numeric=True),
                    doc.Cell(format_number(float(values.max())) if runs else "—", numeric=True),
                    doc.Cell(f"{np.mean(evaluations):.0f}" if evaluations else "—", numeric=True),
                    doc.Cell(f"{np.mean(seconds):.3g}" if seconds else "—", numeric=True)])
        return doc.Table("Runs per problem and algorithm (finished/planned)", header, rows,
                         ["∞: the run found no finite fitness (null in runs.jsonl)."])

    def infeasible_table(self):
        runs = [x for x in self.results.runs if not x.feasible or not x.finite]
        if not runs:
            return None
        runs.sort(key=lambda x: (self.results.problems.index(x.problem),
                                 self.results.algorithms.index(x.algorithm), x.run))
        header = [[doc.HeaderCell(t) for t in ("Problem", "Algorithm", "Run", "Seed",
                                               "Best fitness", "Violation", "Stop reason")]]
        rows = [[doc.Cell(x.problem), doc.Cell(x.algorithm), doc.Cell(str(x.run), numeric=True),
                 doc.Cell(str(x.seed), numeric=True),
                 doc.Cell(format_number(x.best_fitness) if x.finite else "∞ (none finite)",
                          numeric=True),
                 doc.Cell(format_number(x.violation), numeric=True),
                 doc.Cell(x.stop_reason or "—")] for x in runs[:MAX_LISTED * 5]]
        notes = ["These runs ended without a feasible solution; their values are in the tables "
                 "above only where finite. Violation: how far the best solution is from feasible "
                 "(the problem's constraint violation, e.g. how deep a path reaches into collision "
                 "zones)."]
        if len(runs) > len(rows):
            notes.append(f"... and {len(runs) - len(rows)} more (see runs.csv).")
        return doc.Table(f"{len(runs)} run{'s' if len(runs) > 1 else ''} without a feasible "
                         f"solution", header, rows, notes)

    # ---- summary -------------------------------------------------------------------------
    def experiment_blocks(self):
        r, m, e = self.results, self.results.manifest, self.results.experiment
        build = m.get("starling") or {}
        machine = m.get("machine") or {}
        seconds = [x.wall_seconds for x in r.runs if isinstance(x.wall_seconds, (int, float))]
        items = [
            ("Experiment", str(e.get("name", "—"))),
            ("Experiment file", str(e.get("file") or "—")),
            ("Seed", str(e.get("seed", "—"))),
            ("Runs per problem and algorithm", str(r.runs_per_cell)),
            ("Termination", _termination(e.get("termination"))),
            ("Runs finished", f"{len(r.runs)} of {r.runs_total}"),
            ("Started", str(m.get("started") or "—")),
            ("Finished", str(m.get("finished") or "not finished")),
            ("Elapsed", _elapsed(m.get("started"), m.get("finished"))),
            ("Run time (sum over runs)", f"{sum(seconds):.1f} s" if seconds else "—"),
            ("Threads", str(m.get("threads", "—"))),
            ("starling", " ".join(str(build[k]) for k in ("version", "commit", "compiler")
                                  if build.get(k))),
            ("Machine", ", ".join(f"{machine[k]}" + (" cores" if k == "cores" else "")
                                  for k in ("hostname", "cores", "os") if machine.get(k))),
        ]
        blocks = [doc.Heading(2, "Experiment"),
                  doc.Table("", [[doc.HeaderCell("Item"), doc.HeaderCell("Value")]],
                            [[doc.Cell(k), doc.Cell(v or "—")] for k, v in items])]
        problems = []
        for p in r.problems:
            info = r.problem_info[p]
            kind = ("UAV path" + (f", {info.metadata.get('mode')} mode"
                                  if info.metadata.get("mode") else "")) if is_uav_path(info) \
                else ("benchmark, f* = " + format_number(self.optima[p]) if p in self.optima else "—")
            problems.append([doc.Cell(p), doc.Cell(info.name or "—"),
                             doc.Cell(_parameters(info.parameters)), doc.Cell(kind)])
        blocks.append(doc.Table("Problems", [[doc.HeaderCell(t) for t in
                                              ("Label", "Problem", "Parameters", "Kind")]], problems))
        algorithms = []
        for a in r.algorithms:
            info = r.algorithm_info.get(a, {})
            encoding = info.get("encoding") or {}
            encoding_text = encoding.get("name", "—") if isinstance(encoding, dict) else str(encoding)
            if isinstance(encoding, dict) and encoding.get("parameters"):
                encoding_text += f" ({_parameters(encoding['parameters'])})"
            algorithms.append([doc.Cell(a, colour=self.palette.colour(a)),
                               doc.Cell(str(info.get("name", "—"))),
                               doc.Cell(encoding_text), doc.Cell(_parameters(info.get("parameters"))),
                               doc.Cell(_termination(info.get("termination")))])
        blocks.append(doc.Table("Algorithms (colours are the same in every figure)",
                                [[doc.HeaderCell(t) for t in ("Label", "Algorithm", "Encoding",
                                                              "Parameters", "Termination")]],
                                algorithms))
        return blocks

    def notice_blocks(self, reading_warnings):
        r = self.results
        blocks = []
        if r.partial:
            items = [m.describe() for m in r.missing[:MAX_LISTED]]
            if len(r.missing) > MAX_LISTED:
                items.append(f"... and {len(r.missing) - MAX_LISTED} more problem × algorithm "
                             f"cells with missing runs")
            text = r.partial_description() + " The tables and figures cover the finished runs"
            text += "; missing:" if items else "."
            blocks.append(doc.Notice(text, items))
        problems = list(reading_warnings) + self.notices
        if problems:
            blocks.append(doc.Notice("Not everything could be reported:", problems))
        return blocks

    # ---- the whole -----------------------------------------------------------------------
    def write(self, now=None, jobs=1, start_method=None):
        os.makedirs(self.report_dir, exist_ok=True)
        tables = []

        def make_tables():  # in this process, while the workers draw the figures
            tables.extend(self.experiment_blocks() + self.statistics_blocks())
        self.draw_figures(jobs, start_method, meanwhile=make_tables)
        name = str(self.results.experiment.get("name") or os.path.basename(self.results.directory))
        title = f"Experiment report: {name}"
        blocks = [doc.Heading(1, title)]
        blocks.append(doc.Paragraph(f"Results directory: `{os.path.abspath(self.results.directory)}`."))
        blocks += self.notice_blocks(self.results.warnings)
        blocks += self.interactive_blocks()  # the report opens on the 3D view
        blocks += tables  # the experiment, then the statistics
        blocks += self.figure_blocks()
        now = now or datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        footer = (f"Written by `starling report` on {now}. Every figure is in figures/ as PNG "
                  f"(150 dpi) and PDF.")
        with open(os.path.join(self.report_dir, "index.html"), "w", encoding="utf-8") as f:
            f.write(render_html(title, blocks, footer))
        with open(os.path.join(self.report_dir, "README.md"), "w", encoding="utf-8") as f:
            f.write(render_markdown(title, blocks, footer))
        with open(os.path.join(self.report_dir, "figures.json"), "w", encoding="utf-8") as f:
            json.dump([vars(x) for x in self.figures], f, indent=1)
        return os.path.join(self.report_dir, "index.html")

    def figure_blocks(self):
        blocks = [doc.Heading(2, "Figures")]
        number = 0

        def add(figure_file):
            nonlocal number
            number += 1
            blocks.append(doc.Figure(number, figure_file))

        sections = [("convergence", "Convergence"), ("distributions", "Final values")]
        for section, heading in sections:
            files = [f for f in self.figures if f.section == section]
            if files:
                blocks.append(doc.Heading(3, heading))
                for f in files:
                    add(f)
        for problem, files in self.path_figures:
            blocks.append(doc.Heading(3, f"Paths: {problem}"))
            for f in files:
                add(f)
        if number == 0:
            blocks.append(doc.Paragraph("No figure could be drawn (see the notes above)."))
        return blocks


def _parameters(parameters):
    if not isinstance(parameters, dict) or not parameters:
        return "—"
    return ", ".join(f"{k}={v if isinstance(v, str) else json.dumps(v)}"
                     for k, v in parameters.items())


def _termination(termination):
    if not isinstance(termination, dict) or not termination:
        return "—"
    return ", ".join(f"{k} {format_number(v) if isinstance(v, float) else v}"
                     for k, v in termination.items())


def _parse_time(text):
    if not isinstance(text, str):
        return None
    try:
        return datetime.datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        return None


def _elapsed(started, finished):
    a, b = _parse_time(started), _parse_time(finished)
    if a is None or b is None:
        return "—"
    seconds = (b - a).total_seconds()
    if not math.isfinite(seconds) or seconds < 0:
        return "—"
    minutes, s = divmod(int(round(seconds)), 60)
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes:02d} min {s:02d} s" if hours else f"{minutes} min {s:02d} s"


def build_report(results, report_dir, stats_mode="auto", log=None, jobs=1, start_method=None):
    """Writes the report, drawing the figures with up to `jobs` worker processes; returns (path
    of index.html, the Report)."""
    report = Report(results, report_dir, stats_mode, log)
    return report.write(jobs=jobs, start_method=start_method), report
