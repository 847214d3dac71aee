// The page around the 3D view: a title bar with the run's outcome, the head camera's frame and
// the summary beside the view, and the play, pause, speed and time controls under it.

const STYLE = `
  html, body { margin: 0; height: 100%; font: 14px system-ui, sans-serif; color: #222; }
  body { display: grid; grid-template-rows: auto 1fr auto; grid-template-columns: 1fr 340px; }
  header { grid-column: 1 / 3; padding: 8px 12px; background: #24292f; color: #fff;
           display: flex; gap: 12px; align-items: center; }
  header .badge { padding: 2px 8px; border-radius: 4px; font-weight: 600; }
  .success { background: #2da44e; } .failure { background: #cf222e; }
  #view { position: relative; min-height: 0; }
  #view canvas { display: block; width: 100%; height: 100%; }
  aside { padding: 10px; overflow: auto; background: #f6f8fa; border-left: 1px solid #d0d7de; }
  aside img { width: 100%; display: block; background: #000; }
  aside h2 { font-size: 13px; margin: 10px 0 4px; text-transform: uppercase; color: #57606a; }
  aside table { border-collapse: collapse; width: 100%; }
  aside table { table-layout: fixed; }
  aside td { padding: 2px 4px; border-bottom: 1px solid #e5e8eb; vertical-align: top;
             overflow-wrap: anywhere; }
  aside td:first-child { color: #57606a; }
  footer { grid-column: 1 / 3; display: flex; gap: 10px; align-items: center; padding: 8px 12px;
           border-top: 1px solid #d0d7de; flex-wrap: wrap; }
  footer input[type=range] { flex: 1; min-width: 200px; }
  footer .time { font-variant-numeric: tabular-nums; min-width: 150px; }
  footer label { user-select: none; }
  .legend { position: absolute; left: 10px; bottom: 10px; background: rgba(255,255,255,0.85);
            padding: 6px 8px; border-radius: 4px; font-size: 12px; line-height: 1.6; }
  .legend span.key { display: inline-block; width: 22px; height: 0; margin-right: 6px;
                     vertical-align: middle; border-top: 2px solid; }
  .legend span.key.dashed { border-top-style: dashed; }
  .legend span.key.filled { height: 8px; border: 0; opacity: 0.5; }
`;

function element(tag, attributes = {}, text = '') {
  const node = document.createElement(tag);
  Object.assign(node, attributes);
  if (text) {
    node.textContent = text;
  }
  return node;
}

function formatValue(value) {
  if (typeof value === 'number') {
    return Number.isInteger(value) ? String(value) : value.toPrecision(4);
  }
  if (Array.isArray(value)) {
    return value.map(formatValue).join('; ');
  }
  return value === null ? '—' : String(value);
}

// The summary's scalar entries, the nested ones by dotted key (one level).
function summaryRows(summary) {
  const rows = [];
  for (const [key, value] of Object.entries(summary)) {
    if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
      for (const [inner, innerValue] of Object.entries(value)) {
        if (innerValue === null || typeof innerValue !== 'object' || Array.isArray(innerValue)) {
          rows.push([`${key}.${inner}`, innerValue]);
        }
      }
    } else {
      rows.push([key, value]);
    }
  }
  return rows;
}

function hex(colour) {
  return `#${colour.toString(16).padStart(6, '0')}`;
}

function legend(entries) {
  const box = element('div', { className: 'legend' });
  for (const { label, colours, style } of entries) {
    const row = element('div');
    for (const colour of colours) {
      const key = element('span', { className: `key ${style}` });
      key.style.borderColor = hex(colour);
      key.style.background = style === 'filled' ? hex(colour) : '';
      row.append(key);
    }
    row.append(label);
    box.append(row);
  }
  return box;
}

export function buildPage(data, layerNames, legendEntries) {
  document.head.append(element('style', {}, STYLE));
  const { summary } = data;
  const header = element('header');
  header.append(element('strong', {}, 'servowalk replay'));
  header.append(element('span', {}, `${summary.scenario ?? ''} · ${summary.robot ?? ''} · ${summary.mode ?? ''}`));
  header.append(element('span', { className: `badge ${summary.success ? 'success' : 'failure'}` },
    summary.success ? 'success' : 'failed'));
  const view = element('div', { id: 'view' });
  view.append(legend(legendEntries));
  const aside = element('aside');
  const camera = element('img', { id: 'camera-frame', alt: 'head camera' });
  const cameraCaption = element('div', { id: 'camera-caption' });
  if (data.frames.length > 0) {
    aside.append(element('h2', {}, 'Head camera'), camera, cameraCaption);
  }
  aside.append(element('h2', {}, 'Failures'));
  aside.append(element('div', {}, (summary.failures ?? []).join('; ') || 'none'));
  aside.append(element('h2', {}, 'Summary'));
  const table = element('table');
  for (const [key, value] of summaryRows(summary)) {
    const row = element('tr');
    row.append(element('td', {}, key), element('td', {}, formatValue(value)));
    table.append(row);
  }
  aside.append(table);
  const footer = element('footer');
  const play = element('button', { id: 'play', type: 'button' }, 'Play');
  const slider = element('input', { id: 'time', type: 'range', min: 0, step: 'any' });
  const time = element('span', { className: 'time', id: 'time-label' });
  const speed = element('select', { id: 'speed' });
  for (const factor of [0.1, 0.25, 0.5, 1, 2, 4]) {
    speed.append(element('option', { value: factor, selected: factor === 1 }, `${factor}×`));
  }
  const follow = element('input', { type: 'checkbox', id: 'follow', checked: true });
  const followLabel = element('label');
  followLabel.append(follow, ' follow the robot');
  footer.append(play, slider, time, speed, followLabel);
  const layers = {};
  for (const name of layerNames) {
    const box = element('input', { type: 'checkbox', checked: true });
    const label = element('label');
    label.append(box, ` ${name}`);
    footer.append(label);
    layers[name] = box;
  }
  document.body.append(header, view, aside, footer);
  return { view, camera, cameraCaption, play, slider, time, speed, follow, layers };
}
