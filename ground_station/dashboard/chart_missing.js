// Stand-in embedded when Chart.js (Debian libjs-chart.js) was not installed at
// build time: the page shows this message instead of the charts.
window.SWARM_CHART_MISSING =
  "Chart.js was not installed when this dashboard was built: apt-get install libjs-chart.js (or ./swarm deps), then rebuild.";
