// The in-page self-check of tests/test_leaderboard_browser.cc: the test puts this script at the start of the
// leaderboard page's <head>, opens the page in headless Chromium with --dump-dom, and reads the result from the
// element <pre id="browser-check"> this script adds once the page has loaded: a first line "viewport N", then one
// line per problem (none when the page reads well). The page itself carries no test code.
"use strict";
(() => {
  const kMaxLabel = 40;           // characters of a legend entry or of the label in an agent cell
  const kMinPlotShare = 0.5;      // the plot keeps at least this share of a chart's height (the legend the rest)
  const kMaxAgentCellPx = 300;    // the agent column is a name, not a config

  const problems = [];
  const text = (args) => args.map((a) => (a instanceof Error ? a.message : String(a))).join(" ");
  for (const level of ["error", "warn"]) {
    const original = console[level].bind(console);
    console[level] = (...args) => {
      problems.push(`console.${level}: ${text(args)}`);
      original(...args);
    };
  }
  // Capture phase: also the load errors of <script src> and other resources, which do not bubble.
  window.addEventListener("error", (event) => {
    if (event.target instanceof Element) {
      const element = event.target;
      problems.push(`failed to load <${element.tagName.toLowerCase()}> ${element.src || element.href || ""}`);
    } else {
      problems.push(`uncaught error: ${event.message}`);
    }
  }, true);
  window.addEventListener("unhandledrejection", (event) => problems.push(`unhandled rejection: ${event.reason}`));

  const characters = (s) => [...s].length;
  const titleOf = (node) => {
    const section = node.closest("section");
    const heading = section && section.querySelector("h2");
    return heading ? heading.textContent : "(no section)";
  };

  function check() {
    const root = document.documentElement;
    const viewport = root.clientWidth;
    if (root.dataset.renderError !== undefined) {
      problems.push(`the page reported an error: ${root.dataset.renderError}`);
    }
    const chartsRendered = Number(root.dataset.chartsRendered);
    if (root.dataset.chartsRendered === undefined || !Number.isInteger(chartsRendered)) {
      problems.push("the page's script did not finish (no data-charts-rendered marker)");
    }

    // Nothing wider than the window: no horizontal scrolling, every table inside the viewport.
    if (root.scrollWidth > viewport) {
      problems.push(`the page is ${root.scrollWidth} px wide, the viewport ${viewport} px`);
    }
    document.querySelectorAll("table").forEach((table) => {
      const box = table.getBoundingClientRect();
      if (box.left < 0 || box.right > viewport) {
        problems.push(`table of ${titleOf(table)}: spans ${Math.round(box.left)}..${Math.round(box.right)} px, ` +
                      `wider than the ${viewport} px viewport`);
      }
      for (const tr of table.rows) {
        for (const cell of tr.cells) {
          if (cell.scrollWidth > cell.clientWidth + 1) {
            problems.push(`table of ${titleOf(table)}: "${cell.textContent.slice(0, 60)}" overflows its cell ` +
                          `(${cell.scrollWidth} px in ${cell.clientWidth} px)`);
          }
        }
        if (tr.rowIndex === 0 || tr.classList.contains("published")) continue;
        const agent = tr.cells[0];
        const width = agent.getBoundingClientRect().width;
        if (width > kMaxAgentCellPx) {
          problems.push(`table of ${titleOf(table)}: agent cell "${agent.textContent.slice(0, 60)}" is ` +
                        `${Math.round(width)} px wide (at most ${kMaxAgentCellPx})`);
        }
        const label = agent.querySelector(".label");
        if (!label) {
          problems.push(`table of ${titleOf(table)}: agent cell "${agent.textContent.slice(0, 60)}" has no label`);
        } else if (characters(label.textContent) > kMaxLabel) {
          problems.push(`table of ${titleOf(table)}: agent label "${label.textContent}" has ` +
                        `${characters(label.textContent)} characters (at most ${kMaxLabel})`);
        }
      }
    });

    // Legends: short entries, and none covering the plots. A table's charts share one legend above them (an HTML
    // list, ul.legend); a chart's own Chart.js legend, where one is shown, is held to the same.
    const longEntry = (where, entry) => {
      if (characters(entry) > kMaxLabel) {
        problems.push(`${where}: legend entry "${entry}" has ${characters(entry)} characters (at most ${kMaxLabel})`);
      }
    };
    document.querySelectorAll("ul.legend li").forEach((item) => longEntry(titleOf(item), item.textContent));
    const charts = typeof Chart === "undefined" ? [] : Object.values(Chart.instances);
    if (Number.isInteger(chartsRendered) && charts.length !== chartsRendered) {
      problems.push(`the page says it drew ${chartsRendered} charts, Chart.js has ${charts.length}`);
    }
    for (const chart of charts) {
      const where = `${titleOf(chart.canvas)}, chart "${chart.options.plugins.title.text}"`;
      if (chart.options.plugins.legend.display !== false) {
        for (const item of chart.legend.legendItems || []) longEntry(where, item.text);
      } else {
        // Every dataset has its entry in the table's shared legend.
        const section = chart.canvas.closest("section");
        const entries = new Set([...section.querySelectorAll("ul.legend li")].map((item) => item.textContent));
        for (const dataset of chart.data.datasets) {
          if (!entries.has(dataset.label)) problems.push(`${where}: "${dataset.label}" has no legend entry`);
        }
      }
      const plot = chart.chartArea.bottom - chart.chartArea.top;
      if (plot < kMinPlotShare * chart.height) {
        problems.push(`${where}: the plot has ${Math.round(plot)} of the chart's ${chart.height} px ` +
                      `(the legend takes the rest)`);
      }
    }

    // Every config id an agent cell shows is listed exactly once under its table, and every listed one is used.
    document.querySelectorAll("section").forEach((section) => {
      const shown = new Set([...section.querySelectorAll("td .label[data-config-id]")].map((a) => a.dataset.configId));
      const listed = [...section.querySelectorAll(".configs [data-config-id]")].map((p) => p.dataset.configId);
      for (const id of shown) {
        const times = listed.filter((l) => l === id).length;
        if (times !== 1) problems.push(`${titleOf(section)}: config ${id} is listed ${times} times under the table`);
      }
      for (const id of listed) {
        if (!shown.has(id)) problems.push(`${titleOf(section)}: config ${id} is listed but no row shows it`);
      }
    });

    const result = document.createElement("pre");
    result.id = "browser-check";
    result.textContent = [`viewport ${viewport}`, ...problems].join("\n");
    document.body.append(result);
  }

  window.addEventListener("load", () => {
    try {
      check();
    } catch (error) {
      const result = document.createElement("pre");
      result.id = "browser-check";
      result.textContent = `viewport ${document.documentElement.clientWidth}\nthe check itself failed: ${error}`;
      document.body.append(result);
    }
  });
})();
