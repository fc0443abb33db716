// Sortable tables: a button in each column heading sorts the rows by that column; aria-sort says
// how. Numeric columns sort by the exact value in data-value (empty cells last). A table wider
// than its card gets data-overflow, which shows the hint to scroll it.
"use strict";
(function () {
  function cellKey(row, index, numeric) {
    const cell = row.children[index];
    if (!numeric) return cell.textContent.trim();
    const v = cell.dataset.value;
    return v === undefined || v === "" ? NaN : Number(v);
  }
  function sortBy(table, th, numeric) {
    const index = Array.from(th.parentNode.children).indexOf(th);
    const ascending = th.getAttribute("aria-sort") !== "ascending";
    table.querySelectorAll("thead th").forEach((h) => h.setAttribute("aria-sort", "none"));
    th.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    const body = table.tBodies[0];
    const rows = Array.from(body.rows);
    rows.sort((a, b) => {
      const x = cellKey(a, index, numeric), y = cellKey(b, index, numeric);
      if (numeric) {
        if (Number.isNaN(x)) return 1;
        if (Number.isNaN(y)) return -1;
        return ascending ? x - y : y - x;
      }
      const c = x.localeCompare(y, undefined, { numeric: true });
      return ascending ? c : -c;
    });
    rows.forEach((r) => body.appendChild(r));
  }
  // Per seed or aggregated: show the rows of one seed only.
  const seedFilter = document.getElementById("seed-filter");
  if (seedFilter) {
    seedFilter.hidden = false;
    document.getElementById("stats-seed").addEventListener("change", (e) => {
      const seed = e.target.value;
      document.querySelectorAll("table.stats tbody tr").forEach((tr) => {
        tr.hidden = seed !== "" && tr.dataset.seed !== seed;
      });
    });
  }
  // A table wider than its card scrolls inside it; mark it so that the page says so.
  const wraps = document.querySelectorAll(".table-wrap");
  function markOverflow() {
    wraps.forEach((w) => { w.toggleAttribute("data-overflow", w.scrollWidth > w.clientWidth + 1); });
  }
  if (wraps.length) {
    markOverflow();
    new ResizeObserver(markOverflow).observe(document.body);
  }
  document.querySelectorAll("table.sortable").forEach((table) => {
    table.querySelectorAll("thead th button[data-sort]").forEach((button) => {
      button.addEventListener("click", () =>
        sortBy(table, button.closest("th"), button.dataset.sort === "number"));
    });
  });
})();
