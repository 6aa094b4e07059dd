// The page's own state: the task file as JSON, the last answer, what is pending.
export const state = { task: null, defaults: null, shownPlot: null, pending: null, running: false, answerWaiters: [], updates: 0, latencies: [], answerLatencies: [], simulationLatencies: [], lastBody: null, simulation: null, simulationPending: null, simulating: false, simulationTimer: null };

export const NUMBER_FIELDS = /(_m_s2|_m_s3|_m_s|_deg_s2|_deg_s3|_deg_s|_s|_kg|_hz|_h)$/;

export const ARRAY_FIELDS = /^(to_m|to_deg|joints_deg|tcp_m)$/;
